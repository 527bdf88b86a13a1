#ifndef VLPG_CORE_SIM_FLOORPLAN_GENERATOR_H_
#define VLPG_CORE_SIM_FLOORPLAN_GENERATOR_H_

#include <cstdint>
#include <string>

#include "core/sim/floorplan.h"
#include "core/sim/floorplan_options.h"

namespace vlpg {

// A furnished floor plan drawn from 'seed' (the same plan for the same seed and options on
// every platform), named 'name': the layout of layout_floorplan(), the furniture of
// furnish_floorplan(), then, while some room has no cell a robot of options.robot_radius_m can
// reach from the start once the plan is rasterized (default WorldRasterOptions), the last-placed
// floor piece of that room is taken out with what stands on it. Every room is reachable in the
// result (when the room itself has no floor piece left, the last-placed one anywhere goes: the
// way in may be blocked in the corridor). Throws std::invalid_argument if 'options' does not
// validate.
Floorplan generate_floorplan(std::uint64_t seed, const std::string& name,
                             const FloorplanOptions& options = {});

}  // namespace vlpg

#endif  // VLPG_CORE_SIM_FLOORPLAN_GENERATOR_H_
