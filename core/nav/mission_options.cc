#include "core/nav/mission_options.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace vlpg {
namespace {

void require(bool ok, const char* field, double value, const char* rule) {
  if (!ok) {
    throw std::invalid_argument(std::string("MissionOptions.") + field + " must be " + rule +
                                ", got " + std::to_string(value));
  }
}

void require_positive(double value, const char* field) {
  require(std::isfinite(value) && value > 0.0, field, value, "positive and finite");
}

}  // namespace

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
  require(max_clusters >= 1, "max_clusters", max_clusters, ">= 1");
  require_positive(max_duration_s, "max_duration_s");
  require(std::isfinite(look_dwell_s) && look_dwell_s >= 0.0, "look_dwell_s", look_dwell_s, ">= 0");
  require(confirm_detections >= 1, "confirm_detections", confirm_detections, ">= 1");
  require(min_detection_score >= 0.0 && min_detection_score <= 1.0, "min_detection_score",
          min_detection_score, "in [0, 1]");
  require_positive(centering_engage_m, "centering_engage_m");
  require_positive(centred_px, "centred_px");
  require_positive(settle_speed_mps, "settle_speed_mps");
  require_positive(settle_turn_radps, "settle_turn_radps");
  require(settle_cycles >= 1, "settle_cycles", settle_cycles, ">= 1");
  require_positive(center_timeout_s, "center_timeout_s");
  require_positive(lost_timeout_s, "lost_timeout_s");
  require_positive(stuck_timeout_s, "stuck_timeout_s");
  require(stuck_replans >= 0, "stuck_replans", stuck_replans, ">= 0");
  require_positive(replan_period_s, "replan_period_s");
  require(std::isfinite(start_search_radius_m) && start_search_radius_m >= 0.0,
          "start_search_radius_m", start_search_radius_m, ">= 0");
  require(std::isfinite(planning_margin_m) && planning_margin_m >= 0.0, "planning_margin_m",
          planning_margin_m, ">= 0");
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
