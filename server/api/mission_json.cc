#include "server/api/mission_json.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "server/http/base64.h"

namespace vlpg::server {

nlohmann::json detection_json(const Detection& d) {
  return {{"u_min", d.u_min}, {"v_min", d.v_min}, {"u_max", d.u_max},
          {"v_max", d.v_max}, {"score", d.score}, {"label", d.label}};
}

nlohmann::json probability_map_json(const ProbabilityMapSnapshot& map) {
  std::string bytes(map.p_l.size(), '\0');
  for (std::size_t i = 0; i < map.p_l.size(); ++i) {
    const float v = std::clamp(map.p_l[i], 0.0f, 1.0f);
    bytes[i] = static_cast<char>(static_cast<unsigned char>(std::lround(v * 255.0f)));
  }
  return {{"kind", "probability"},
          {"width", map.width},
          {"height", map.height},
          {"resolution", map.resolution_m},
          {"origin", pose_json(map.origin)},
          {"p_l", http::base64_encode(bytes)}};
}

nlohmann::json event_payload(const MissionEvent& event) {
  nlohmann::json j = {{"index", event.index},
                      {"stamp", event.stamp_s},
                      {"type", std::string(to_string(event.kind))},
                      {"state", std::string(to_string(event.state))},
                      {"phase", std::string(to_string(event.phase))},
                      {"message", event.message},
                      {"goal", event.goal ? pose_json(*event.goal) : nlohmann::json()}};
  if (!event.path.empty()) {
    nlohmann::json path = nlohmann::json::array();
    for (const Pose2& p : event.path) path.push_back({{"x", p.x}, {"y", p.y}});
    j["path"] = std::move(path);
  }
  if (event.detection) j["detection"] = detection_json(*event.detection);
  if (event.probability_map) j["probability_map"] = probability_map_json(*event.probability_map);
  return j;
}

std::string mission_frame_path(std::int64_t id) {
  return "/api/v1/missions/" + std::to_string(id) + "/frame.jpg";
}

nlohmann::json mission_json(const MissionRow& row) {
  nlohmann::json result = nlohmann::json::parse(row.result, nullptr, false);
  if (result.is_discarded()) result = nlohmann::json::object();
  return {{"id", row.id},
          {"text", row.text},
          {"object", row.object},
          {"state", std::string(to_string(row.state))},
          {"reason", row.reason},
          {"created_at", row.created_at},
          {"updated_at", row.updated_at},
          {"result", std::move(result)}};
}

nlohmann::json event_row_json(const MissionEventRow& row) {
  nlohmann::json payload = nlohmann::json::parse(row.payload, nullptr, false);
  if (payload.is_discarded()) payload = nlohmann::json::object();
  nlohmann::json j = {{"seq", row.seq},
                      {"mission_id", row.mission_id},
                      {"stamp", row.stamp_s},
                      {"type", row.type},
                      {"payload", std::move(payload)}};
  if (row.exploration_id) {  // An exploration's event: no mission.
    j["mission_id"] = nullptr;
    j["exploration_id"] = *row.exploration_id;
  }
  return j;
}

}  // namespace vlpg::server
