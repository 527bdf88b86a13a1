#include "server/api/exploration_json.h"

#include <cmath>
#include <string>

#include "server/http/api_error.h"

namespace vlpg::server {
namespace {

using nlohmann::json;

std::optional<double> positive_bound(const json& body, const char* key) {
  const auto it = body.find(key);
  if (it == body.end() || it->is_null()) return std::nullopt;
  if (!it->is_number()) {
    throw http::ApiError(400, "invalid_value", std::string(key) + " must be a number", key);
  }
  const double v = it->get<double>();
  if (!(std::isfinite(v) && v > 0.0)) {
    throw http::ApiError(400, "invalid_value", std::string(key) + " must be > 0", key);
  }
  return v;
}

json parsed_or_empty(const std::string& text) {
  json j = json::parse(text, nullptr, false);
  return j.is_discarded() ? json::object() : j;
}

json stamp_or_null(const std::string& stamp) { return stamp.empty() ? json() : json(stamp); }

}  // namespace

ExplorationBounds exploration_bounds(const json& body) {
  if (!body.is_object()) {
    throw http::ApiError(400, "malformed_json", "the body must be a JSON object");
  }
  for (const auto& [key, value] : body.items()) {
    if (key != "max_robot_time_s" && key != "max_area_m2") {
      throw http::ApiError(400, "unknown_field", "unknown field '" + key + "'", key);
    }
  }
  return {positive_bound(body, "max_robot_time_s"), positive_bound(body, "max_area_m2")};
}

json bounds_json(const ExplorationBounds& bounds) {
  return {{"max_robot_time_s", bounds.max_robot_time_s ? json(*bounds.max_robot_time_s) : json()},
          {"max_area_m2", bounds.max_area_m2 ? json(*bounds.max_area_m2) : json()}};
}

json exploration_progress_json(const ExplorationProgress& progress, std::int64_t nodes_added) {
  return {{"robot_time_s", progress.robot_time_s},
          {"explored_m2", progress.explored_m2},
          {"seen_fraction", progress.seen_fraction},
          {"nodes_added", nodes_added},
          {"frontiers_left", progress.frontiers}};
}

const char* to_string(ExplorationStop stop) {
  switch (stop) {
    case ExplorationStop::kNoReachableFrontier:
      return "no_reachable_frontier";
    case ExplorationStop::kMaxRobotTime:
      return "max_robot_time";
    case ExplorationStop::kStoppedByView:
      return "stopped_by_view";
    case ExplorationStop::kCanceled:
      return "canceled";
  }
  return "?";
}

json exploration_json(const ExplorationRow& row) {
  return {{"id", row.id},
          {"state", std::string(to_string(row.state))},
          {"reason", row.reason},
          {"created_at", row.created_at},
          {"started_at", stamp_or_null(row.started_at)},
          {"ended_at", stamp_or_null(row.ended_at)},
          {"bounds", parsed_or_empty(row.bounds)},
          {"progress", parsed_or_empty(row.progress)},
          {"result", parsed_or_empty(row.result)}};
}

}  // namespace vlpg::server
