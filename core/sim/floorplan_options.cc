#include "core/sim/floorplan_options.h"

#include "core/options/option_checks.h"

namespace vlpg {

void FloorplanOptions::validate() const {
  const OptionChecks checks("FloorplanOptions");
  checks.positive(min_house_width_m, "min_house_width_m");
  checks.require(max_house_width_m >= min_house_width_m, "max_house_width_m", max_house_width_m,
                 ">= min_house_width_m");
  checks.positive(min_room_depth_m, "min_room_depth_m");
  checks.require(max_room_depth_m >= min_room_depth_m, "max_room_depth_m", max_room_depth_m,
                 ">= min_room_depth_m");
  checks.positive(min_room_width_m, "min_room_width_m");
  checks.require(mean_room_width_m >= min_room_width_m, "mean_room_width_m", mean_room_width_m,
                 ">= min_room_width_m");
  checks.require(min_corridor_m > 4.0 * robot_radius_m, "min_corridor_m", min_corridor_m,
                 "> 2 robot diameters");
  checks.require(max_corridor_m >= min_corridor_m, "max_corridor_m", max_corridor_m,
                 ">= min_corridor_m");
  checks.require(min_door_m > 2.0 * robot_radius_m, "min_door_m", min_door_m,
                 "> the robot's diameter");
  checks.require(max_door_m >= min_door_m, "max_door_m", max_door_m, ">= min_door_m");
  checks.require(min_room_width_m > max_door_m + 0.6, "min_room_width_m", min_room_width_m,
                 "> max_door_m + 0.6 (a door and its jambs)");
  checks.positive(outer_wall_m, "outer_wall_m");
  checks.positive(inner_wall_m, "inner_wall_m");
  checks.probability(open_plan_probability, "open_plan_probability");
  checks.probability(side_door_probability, "side_door_probability");
  checks.non_negative(door_keep_out_m, "door_keep_out_m");
  checks.non_negative(start_keep_out_m, "start_keep_out_m");
  checks.non_negative(aisle_m, "aisle_m");
  checks.require(max_clutter_per_room >= 0, "max_clutter_per_room", max_clutter_per_room, ">= 0");
  checks.require(max_small_per_surface >= 0, "max_small_per_surface", max_small_per_surface,
                 ">= 0");
  checks.require(placement_tries >= 1, "placement_tries", placement_tries, ">= 1");
  checks.positive(robot_radius_m, "robot_radius_m");
}

}  // namespace vlpg
