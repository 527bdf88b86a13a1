#ifndef VLPG_CORE_SIM_FLOORPLAN_LAYOUT_H_
#define VLPG_CORE_SIM_FLOORPLAN_LAYOUT_H_

#include "core/sim/floorplan.h"
#include "core/sim/floorplan_options.h"
#include "core/sim/floorplan_random.h"

namespace vlpg {

// Draws the walls, rooms and doors of an unfurnished floor plan from 'random': a rectangular
// house with its lower-left outer corner at the origin, a corridor (the room "hallway") across
// it and a band of rooms on either side, each room opening onto the corridor through a door (or,
// open plan, with no wall to it), some with a second door to a neighbour. Half of the plans run
// the corridor along y. Rooms are given kinds: the largest is the living room, the next the
// kitchen, the smallest of four or more a bathroom, the others bedrooms, a kids room, an office
// or a storage room. 'start' is the corridor's middle, facing along it. Assumes 'options'
// validated.
Floorplan layout_floorplan(const FloorplanOptions& options, FloorplanRandom& random);

}  // namespace vlpg

#endif  // VLPG_CORE_SIM_FLOORPLAN_LAYOUT_H_
