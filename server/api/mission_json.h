#ifndef VLPG_SERVER_API_MISSION_JSON_H_
#define VLPG_SERVER_API_MISSION_JSON_H_

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/geometry/pose2.h"
#include "core/nav/mission_types.h"
#include "core/perception/detection.h"
#include "core/search/probability_map_snapshot.h"
#include "db/mission_store.h"
#include "server/api/pose_json.h"

namespace vlpg::server {

// The JSON shapes of missions on REST and the stream (README "API"); poses as pose_json.
nlohmann::json detection_json(const Detection& detection);
// {"kind":"probability","width","height","resolution","origin","p_l"}: p_l as base64 of
// width * height bytes, round(p_l * 255), row-major from the lower-left cell.
nlohmann::json probability_map_json(const ProbabilityMapSnapshot& map);
// The payload stored with and streamed for a controller event (without the mission id).
nlohmann::json event_payload(const MissionEvent& event);
// Where the frame a mission ended on is served: /api/v1/missions/<id>/frame.jpg.
std::string mission_frame_path(std::int64_t id);
// A stored mission: its row with 'result' parsed.
nlohmann::json mission_json(const MissionRow& row);
// A stored event: {"seq","mission_id","stamp","type","payload"}; an exploration's has
// "mission_id": null and "exploration_id".
nlohmann::json event_row_json(const MissionEventRow& row);

}  // namespace vlpg::server

#endif  // VLPG_SERVER_API_MISSION_JSON_H_
