#ifndef VLPG_CORE_SIM_FLOORPLAN_FURNISHER_H_
#define VLPG_CORE_SIM_FLOORPLAN_FURNISHER_H_

#include <vector>

#include "core/sim/floorplan.h"
#include "core/sim/floorplan_options.h"
#include "core/sim/floorplan_random.h"

namespace vlpg {

// Furnishes every room of 'plan' from its kind's furniture (core/sim/furniture_catalog.h):
// pieces against walls, free-standing ones with an aisle around them, wall-mounted ones, a
// ceiling light, open shelving units as a back panel and boards, small objects on tables,
// counters and boards, and floor clutter. Nothing that stands on the floor is put in front of a
// door or at the start. Boxes are axis-aligned (yaw 0 or 90 deg) and named "<category>_<n>"
// (spaces as '_', n counting the category from 1), as load_world_geometry names them.
// Appends to plan.geometry.objects and plan.room_of_object; returns, per object, the group it
// was placed with (a piece, its parts and what stands on it), numbered from 0 in order.
std::vector<int> furnish_floorplan(Floorplan& plan, const FloorplanOptions& options,
                                   FloorplanRandom& random);

}  // namespace vlpg

#endif  // VLPG_CORE_SIM_FLOORPLAN_FURNISHER_H_
