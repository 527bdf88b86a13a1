#ifndef VLPG_CORE_NAV_MISSION_OPTIONS_H_
#define VLPG_CORE_NAV_MISSION_OPTIONS_H_

#include "core/geometry/camera_model.h"
#include "core/graph/viewpoint_query.h"
#include "core/nav/rotation_shim.h"
#include "core/planning/centering/object_centering.h"
#include "core/planning/costmap.h"
#include "core/planning/global/grid_search_options.h"
#include "core/planning/local/waypoint_follower_options.h"
#include "core/search/local_search.h"

namespace vlpg {

// What a mission does, and with which parts of the method (paper Sec. V-C's ablation: the
// baselines switch parts off).
struct MissionOptions {
  bool centering = true;     // Object centering in the local planner (Sec. IV-A).
  bool local_search = true;  // Probability-map local search when not in view (Sec. IV-B).
  // After the local search of one cluster fails, drive to the next-ranked cluster's best
  // viewpoint (the paper's Buddha-statue failure, Sec. V-D). Off in the paper's method.
  bool next_cluster_fallback = false;
  int max_clusters = 3;  // Clusters visited at most with the fallback, >= 1.

  // An episode fails after 5 simulated minutes (paper Sec. V-C), s, > 0.
  double max_duration_s = 300.0;
  double look_dwell_s = 1.0;         // At a viewpoint, how long to wait for a detection, s, >= 0.
  int confirm_detections = 3;        // Consecutive detections that make the object found, >= 1.
  double min_detection_score = 0.5;  // Weaker boxes are ignored, in [0, 1].
  double centering_engage_m = 3.0;   // Centering starts this near the goal once found, m, > 0.
  double centred_px = 20.0;          // |u - W/2| below this is centred, px, > 0.
  double settle_speed_mps = 0.05;    // ... at rest below this speed, m/s, > 0.
  double settle_turn_radps = 0.1;    // ... and this turn rate, rad/s, > 0.
  int settle_cycles = 5;             // ... for this many cycles in a row: success, >= 1.
  double center_timeout_s = 30.0;    // Centering ends (success if in view) after this, s, > 0.
  double lost_timeout_s = 2.0;       // No box for this long while centering: look again, s, > 0.
  double stuck_timeout_s = 10.0;     // A goal not 0.25 m closer for this long: replan, s, > 0.
  int stuck_replans = 2;             // New paths tried when stuck before the goal is missed, >= 0.
  double replan_period_s = 3.0;      // Theta* re-run to the current goal this often, s, > 0.
  double start_search_radius_m = 0.5;  // Plans start from a free cell this near when needed, m.
  // Theta*'s lethal radius is the robot's plus this, m, >= 0: gaps the local planner would only
  // squeeze through under its collision probability are planned around instead.
  double planning_margin_m = 0.1;

  CameraOptions camera;                   // The robot's camera (centering, pixel errors).
  ViewpointQueryOptions query;            // Initial viewpoint (Sec. III-B).
  ObjectCenteringOptions centering_term;  // Weights of eqs. 5-7.
  LocalSearchOptions search;              // Sec. IV-B.
  CostmapOptions costmap;                 // Planning costmap of the robot's map.
  GridSearchOptions global_planner;       // Theta*.
  WaypointFollowerOptions follower = default_follower();  // Local planner to the viewpoint.
  RotationShimOptions rotation;  // Turn in place when facing away from the path.

  // The follower for missions: 0.15 m / 0.15 rad goal tolerances and a local-planner search
  // bounded by evaluation counts (120 + 60 rollouts), not the wall clock, so runs repeat.
  static WaypointFollowerOptions default_follower();
  // Throws std::invalid_argument naming the first field (or part) out of range.
  void validate() const;
};

}  // namespace vlpg

#endif  // VLPG_CORE_NAV_MISSION_OPTIONS_H_
