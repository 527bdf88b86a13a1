#include "core/nav/mission_options.h"

#include "core/options/option_checks.h"

namespace vlpg {

WaypointFollowerOptions MissionOptions::default_follower() {
  WaypointFollowerOptions follower;
  follower.goal_tolerance_m = 0.15;
  follower.goal_heading_tolerance_rad = 0.15;
  follower.planner.optimizer.global_max_evaluations = 120;
  follower.planner.optimizer.local_max_evaluations = 60;
  follower.planner.optimizer.time_budget_s = 0.5;
  return follower;
}

void MissionOptions::validate() const {
  const OptionChecks checks("MissionOptions");
  checks.require(max_clusters >= 1, "max_clusters", max_clusters, ">= 1");
  checks.positive(max_duration_s, "max_duration_s");
  checks.non_negative(look_dwell_s, "look_dwell_s");
  checks.require(confirm_detections >= 1, "confirm_detections", confirm_detections, ">= 1");
  checks.require(min_detection_score >= 0.0 && min_detection_score <= 1.0, "min_detection_score",
                 min_detection_score, "in [0, 1]");
  checks.positive(centering_engage_m, "centering_engage_m");
  checks.positive(centred_px, "centred_px");
  checks.positive(settle_speed_mps, "settle_speed_mps");
  checks.positive(settle_turn_radps, "settle_turn_radps");
  checks.require(settle_cycles >= 1, "settle_cycles", settle_cycles, ">= 1");
  checks.positive(center_timeout_s, "center_timeout_s");
  checks.positive(lost_timeout_s, "lost_timeout_s");
  checks.positive(stuck_timeout_s, "stuck_timeout_s");
  checks.require(stuck_replans >= 0, "stuck_replans", stuck_replans, ">= 0");
  checks.positive(replan_period_s, "replan_period_s");
  checks.non_negative(start_search_radius_m, "start_search_radius_m");
  checks.non_negative(planning_margin_m, "planning_margin_m");
  camera.validate();
  query.validate();
  centering_term.validate();
  search.validate();
  costmap.validate();
  global_planner.validate();
  follower.validate();
  rotation.validate();
}

}  // namespace vlpg
