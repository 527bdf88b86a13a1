// /api/v1/missions and /api/v1/events (README "API"): missions after ROS 2 actions, their
// stored events for resync by seq, a mission's probability map as JSON or PNG and the camera
// frame it ended on.

#include "server/api/mission_routes.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "core/perception/keyphrase.h"
#include "server/api/activity_page.h"
#include "server/api/mission_json.h"
#include "server/http/api_error.h"
#include "server/http/base64.h"
#include "server/http/json_body.h"

namespace vlpg::server {
namespace {

using http::ApiError;
using nlohmann::json;

constexpr std::size_t kMaxTextBytes = 500;
constexpr int kMaxPage = 1000;
constexpr int kPngPixelsPerCell = 4;

std::int64_t mission_id(const http::RouteRequest& r) {
  try {
    return http::id_param(r, "id");
  } catch (const ApiError&) {  // The same rule as node ids, with the mission's message.
    throw ApiError(404, "not_found", "no mission " + r.params.at("id"), "id");
  }
}

MissionRow existing(MissionService& missions, std::int64_t id) {
  std::optional<MissionRow> row = missions.get(id);
  if (!row) throw ApiError(404, "not_found", "no mission " + std::to_string(id), "id");
  return *row;
}

http::HttpResponse submit(MissionService& missions, const http::RouteRequest& r) {
  const json body = http::parse_object_body(r.http);
  http::expect_object(body, "", {"text"});
  const std::string text = http::string_value(http::required(body, "text", ""), "text");
  if (text.size() > kMaxTextBytes) {
    throw ApiError(422, "invalid_value",
                   "text must be at most " + std::to_string(kMaxTextBytes) + " bytes of UTF-8",
                   "text");
  }
  try {
    const MissionTicket ticket = missions.submit(text);
    json out = mission_json(ticket.row);
    out["queue_position"] = ticket.queue_position;
    http::HttpResponse response = http::json_response(202, out);
    response.headers.emplace_back("Location", "/api/v1/missions/" + std::to_string(ticket.row.id));
    return response;
  } catch (const NoObjectPhrase& e) {
    throw ApiError(422, "no_object_phrase", e.what(), "text");
  } catch (const MissionService::QueueFull& e) {
    throw ApiError(409, "queue_full", e.what());
  } catch (const MissionService::RobotUnavailable& e) {
    throw ApiError(409, "robot_unavailable", e.what());
  }
}

http::HttpResponse list(MissionService& missions, const http::RouteRequest& r) {
  const ActivityPage page = activity_page(r);
  json rows = json::array();
  for (const MissionRow& row : missions.list(page.state, page.limit, page.before))
    rows.push_back(mission_json(row));
  return http::json_response(200, {{"missions", rows}});
}

http::HttpResponse events(MissionService& missions, const http::RouteRequest& r,
                          std::optional<std::int64_t> mission) {
  if (mission) existing(missions, *mission);
  const std::int64_t after = http::query_integer(r, "after_seq", 0, 0, INT64_MAX);
  const int limit = static_cast<int>(http::query_integer(r, "limit", 500, 1, kMaxPage));
  json rows = json::array();
  for (const MissionEventRow& row : missions.events_after(after, mission, limit)) {
    rows.push_back(event_row_json(row));
  }
  return http::json_response(200, {{"events", rows}});
}

json probability_map_or_404(MissionService& missions, std::int64_t id) {
  existing(missions, id);
  const std::optional<std::string> map = missions.probability_map(id);
  if (!map) {
    throw ApiError(404, "not_found",
                   "mission " + std::to_string(id) + " has no probability map (no local search)",
                   "id");
  }
  return json::parse(*map);  // The one map, as the service stored it.
}

// p_l as a heatmap (OpenCV's JET: blue low, red high), north up, kPngPixelsPerCell per cell.
http::HttpResponse probability_png(const json& map) {
  const int w = map["width"].get<int>();
  const int h = map["height"].get<int>();
  const std::string bytes = http::base64_decode(map["p_l"].get<std::string>()).value_or("");
  cv::Mat gray(h, w, CV_8UC1);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      gray.at<unsigned char>(h - 1 - y, x) =
          static_cast<unsigned char>(bytes[static_cast<std::size_t>(y * w + x)]);
    }
  }
  cv::Mat colour;
  cv::applyColorMap(gray, colour, cv::COLORMAP_JET);
  cv::resize(colour, colour, {w * kPngPixelsPerCell, h * kPngPixelsPerCell}, 0, 0,
             cv::INTER_NEAREST);
  std::vector<unsigned char> png;
  cv::imencode(".png", colour, png);
  http::HttpResponse response;
  response.content_type = "image/png";
  response.body.assign(png.begin(), png.end());
  return response;
}

// The camera frame mission 'id' ended on, its box drawn (the result's seen.frame).
http::HttpResponse final_frame(MissionService& missions, std::int64_t id) {
  existing(missions, id);
  std::optional<std::string> jpeg = missions.final_frame(id);
  if (!jpeg) {
    throw ApiError(404, "not_found",
                   "mission " + std::to_string(id) + " has no final frame (running, or no camera)",
                   "id");
  }
  http::HttpResponse response;
  response.content_type = "image/jpeg";
  response.body = std::move(*jpeg);
  return response;
}

}  // namespace

void register_mission_routes(http::Router& router, MissionService& missions) {
  using http::RouteAccess;
  using http::RouteRequest;
  MissionService* m = &missions;
  router.add("POST", "/api/v1/missions", RouteAccess::kMutating,
             [m](const RouteRequest& r) { return submit(*m, r); });
  router.add("GET", "/api/v1/missions", RouteAccess::kRead,
             [m](const RouteRequest& r) { return list(*m, r); });
  router.add("GET", "/api/v1/missions/{id}", RouteAccess::kRead, [m](const RouteRequest& r) {
    return http::json_response(200, mission_json(existing(*m, mission_id(r))));
  });
  router.add("POST", "/api/v1/missions/{id}/cancel", RouteAccess::kMutating,
             [m](const RouteRequest& r) {
               const std::int64_t id = mission_id(r);
               std::optional<MissionRow> row = m->cancel(id);
               if (!row) throw ApiError(404, "not_found", "no mission " + std::to_string(id), "id");
               return http::json_response(200, mission_json(*row));
             });
  router.add("GET", "/api/v1/missions/{id}/events", RouteAccess::kRead,
             [m](const RouteRequest& r) { return events(*m, r, mission_id(r)); });
  router.add("GET", "/api/v1/events", RouteAccess::kRead,
             [m](const RouteRequest& r) { return events(*m, r, std::nullopt); });
  router.add("GET", "/api/v1/missions/{id}/probability_map", RouteAccess::kRead,
             [m](const RouteRequest& r) {
               return http::json_response(200, probability_map_or_404(*m, mission_id(r)));
             });
  router.add("GET", "/api/v1/missions/{id}/frame.jpg", RouteAccess::kRead,
             [m](const RouteRequest& r) { return final_frame(*m, mission_id(r)); });
  router.add("GET", "/api/v1/missions/{id}/probability_map.png", RouteAccess::kRead,
             [m](const RouteRequest& r) {
               return probability_png(probability_map_or_404(*m, mission_id(r)));
             });
}

}  // namespace vlpg::server
