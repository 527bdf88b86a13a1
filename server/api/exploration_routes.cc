// /api/v1/explorations: start one (mutating), list, get, cancel; the errors are the missions'.

#include "server/api/exploration_routes.h"

#include <string>

#include "server/api/activity_page.h"
#include "server/api/exploration_json.h"
#include "server/http/api_error.h"
#include "server/http/json_body.h"

namespace vlpg::server {
namespace {

using http::ApiError;
using nlohmann::json;

std::int64_t exploration_id(const http::RouteRequest& r) {
  try {
    return http::id_param(r, "id");
  } catch (const ApiError&) {
    throw ApiError(404, "not_found", "no exploration " + r.params.at("id"), "id");
  }
}

ExplorationRow existing(MissionService& activities, std::int64_t id) {
  std::optional<ExplorationRow> row = activities.get_exploration(id);
  if (!row) throw ApiError(404, "not_found", "no exploration " + std::to_string(id), "id");
  return *row;
}

http::HttpResponse submit(MissionService& activities, const http::RouteRequest& r) {
  // The body is optional: no body (or {}) explores with the service's bounds.
  const ExplorationBounds bounds =
      exploration_bounds(r.http.body.empty() ? json::object() : http::parse_object_body(r.http));
  try {
    const ExplorationTicket ticket = activities.explore(bounds);
    json out = exploration_json(ticket.row);
    out["queue_position"] = ticket.queue_position;
    http::HttpResponse response = http::json_response(202, out);
    response.headers.emplace_back("Location",
                                  "/api/v1/explorations/" + std::to_string(ticket.row.id));
    return response;
  } catch (const MissionService::QueueFull& e) {
    throw ApiError(409, "queue_full", e.what());
  } catch (const MissionService::RobotUnavailable& e) {
    throw ApiError(409, "robot_unavailable", e.what());
  }
}

http::HttpResponse list(MissionService& activities, const http::RouteRequest& r) {
  const ActivityPage page = activity_page(r);
  json rows = json::array();
  for (const ExplorationRow& row :
       activities.list_explorations(page.state, page.limit, page.before)) {
    rows.push_back(exploration_json(row));
  }
  return http::json_response(200, {{"explorations", rows}});
}

}  // namespace

void register_exploration_routes(http::Router& router, MissionService& activities) {
  using http::RouteAccess;
  using http::RouteRequest;
  MissionService* a = &activities;
  router.add("POST", "/api/v1/explorations", RouteAccess::kMutating,
             [a](const RouteRequest& r) { return submit(*a, r); });
  router.add("GET", "/api/v1/explorations", RouteAccess::kRead,
             [a](const RouteRequest& r) { return list(*a, r); });
  router.add("GET", "/api/v1/explorations/{id}", RouteAccess::kRead, [a](const RouteRequest& r) {
    return http::json_response(200, exploration_json(existing(*a, exploration_id(r))));
  });
  router.add("POST", "/api/v1/explorations/{id}/cancel", RouteAccess::kMutating,
             [a](const RouteRequest& r) {
               const std::int64_t id = exploration_id(r);
               std::optional<ExplorationRow> row = a->cancel_exploration(id);
               if (!row) {
                 throw ApiError(404, "not_found", "no exploration " + std::to_string(id), "id");
               }
               return http::json_response(200, exploration_json(*row));
             });
}

}  // namespace vlpg::server
