#ifndef VLPG_SERVER_WORLD_WORLD_SPEC_JSON_H_
#define VLPG_SERVER_WORLD_WORLD_SPEC_JSON_H_

#include <filesystem>

#include "core/sim/world_geometry.h"
#include "server/world/world_json.h"

namespace vlpg::server {

// Reads a hand-authored world geometry spec (server/worlds/<name>/house.json):
//   {"name": str, "walls": [{"from": [x, y], "to": [x, y], "thickness": m, "height": m}],
//    "rooms": [{"room": str, "objects": [{"name": str, "category": str, "aliases": [str],
//      "structural": bool, "pose": {"x": m, "y": m, "yaw_deg": deg}, "size": [w, d],
//      "z_min": m, "z_max": m}]}]}
// Wall "thickness" (default 0.1) and "height" (default 2.5), object "name" (default
// "<category>_<n>", spaces as '_', n counting that category from 1), "aliases" (default none)
// and "structural" (default false) are optional. Rooms only group the objects for the reader.
// Unknown keys, duplicate names, non-positive sizes and z_max < z_min are errors: throws
// WorldFileError naming the file and the field, e.g. "rooms[1].objects[3].size".
WorldGeometry load_world_geometry(const std::filesystem::path& path);

}  // namespace vlpg::server

#endif  // VLPG_SERVER_WORLD_WORLD_SPEC_JSON_H_
