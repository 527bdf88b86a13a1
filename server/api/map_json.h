#ifndef VLPG_SERVER_API_MAP_JSON_H_
#define VLPG_SERVER_API_MAP_JSON_H_

#include <nlohmann/json.hpp>

#include "core/map/occupancy_grid.h"

namespace vlpg::server {

// The occupancy map as JSON (GET/PUT /api/v1/map, the "map" stream topic and the robot link):
// {"width", "height", "resolution", "origin": {x, y, theta}, "encoding": "base64-int8",
//  "data": base64 of the cells, row 0 at the bottom, as nav_msgs/OccupancyGrid}.
nlohmann::json map_json(const OccupancyGrid& grid);

// The inverse, strictly: throws http::ApiError naming the field ('path' + key) at fault; 422
// invalid_map for a geometry outside MapLimits (the message names the accepted range).
OccupancyGrid parse_map(const nlohmann::json& body, const std::string& path = "");

}  // namespace vlpg::server

#endif  // VLPG_SERVER_API_MAP_JSON_H_
