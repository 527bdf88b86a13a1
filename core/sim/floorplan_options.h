#ifndef VLPG_CORE_SIM_FLOORPLAN_OPTIONS_H_
#define VLPG_CORE_SIM_FLOORPLAN_OPTIONS_H_

namespace vlpg {

// The ranges a generated floor plan is drawn from: a rectangular house split by a corridor into
// two bands of rooms, each room with a door onto the corridor (core/sim/floorplan_generator.h).
struct FloorplanOptions {
  double min_house_width_m = 9.0;   // Along the corridor, metres, > 0.
  double max_house_width_m = 15.0;  // Metres, >= min_house_width_m.
  double min_room_depth_m = 3.0;    // Room depth from the corridor, metres, > 0.
  double max_room_depth_m = 4.8;    // Metres, >= min_room_depth_m.
  double min_room_width_m = 2.8;    // Room width along the corridor, metres, > 0.
  double mean_room_width_m = 4.2;   // Rooms per band = width / this, rounded, >= min_room_width.
  double min_corridor_m = 1.3;      // Corridor width, metres, > 2 robot diameters.
  double max_corridor_m = 1.8;      // Metres, >= min_corridor_m.
  double min_door_m = 0.9;          // Door clear width, metres, > 0.
  double max_door_m = 1.2;          // Metres, >= min_door_m.
  double outer_wall_m = 0.2;        // Outer wall thickness, metres, >= 2 map cells.
  double inner_wall_m = 0.1;        // Inner wall thickness, metres, >= 2 map cells.
  double open_plan_probability = 0.15;  // A room without a wall to the corridor, [0, 1].
  double side_door_probability = 0.3;   // An extra door to the neighbouring room, [0, 1].
  double door_keep_out_m = 1.0;         // Floor kept free on both sides of a door, metres, >= 0.
  double start_keep_out_m = 0.8;        // ... and around the start, metres, >= 0.
  double aisle_m = 0.7;                 // Free-standing furniture keeps this from others, metres.
  int max_clutter_per_room = 2;         // Floor clutter (boxes, bags) per room, >= 0.
  int max_small_per_surface = 2;        // Small objects on a table, counter or shelf board, >= 0.
  int placement_tries = 40;             // Random positions tried per piece, >= 1.
  double robot_radius_m = 0.2;          // Every room must be reachable by this robot, metres, > 0.

  // Throws std::invalid_argument naming the first field out of range.
  void validate() const;
};

}  // namespace vlpg

#endif  // VLPG_CORE_SIM_FLOORPLAN_OPTIONS_H_
