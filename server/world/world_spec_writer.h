#ifndef VLPG_SERVER_WORLD_WORLD_SPEC_WRITER_H_
#define VLPG_SERVER_WORLD_WORLD_SPEC_WRITER_H_

#include <string>

#include "core/sim/floorplan.h"

namespace vlpg::server {

// The house.json text of 'plan' in the format load_world_geometry() reads (world_spec_json.h):
// its walls, and its objects grouped by room in room order, every name written out, metres
// and degrees rounded to 0.1 mm / 1e-4 deg; 'description' says where it came from.
std::string floorplan_spec_json(const Floorplan& plan, const std::string& description);

}  // namespace vlpg::server

#endif  // VLPG_SERVER_WORLD_WORLD_SPEC_WRITER_H_
