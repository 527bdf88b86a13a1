#ifndef VLPG_CORE_NAV_MISSION_OPTIONS_H_
#define VLPG_CORE_NAV_MISSION_OPTIONS_H_

#include "core/geometry/camera_model.h"
#include "core/graph/viewpoint_query.h"
#include "core/nav/goal_navigator_options.h"
#include "core/nav/object_search_options.h"
#include "core/planning/centering/object_centering.h"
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
  // When the VLPG does not know the object (no cluster passes the query's threshold, or every
  // cluster's local search and the fallback failed): search for it where the graph has no
  // views, with the detector on, then approach and centre it (ObjectSearch). Off here, as in the
  // paper's methods and baselines; the service turns it on.
  bool search_unknown = false;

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

  CameraOptions camera;                   // The robot's camera (centering, pixel errors).
  ViewpointQueryOptions query;            // Initial viewpoint (Sec. III-B).
  ObjectCenteringOptions centering_term;  // Weights of eqs. 5-7.
  LocalSearchOptions search;              // Sec. IV-B.
  // Driving to a viewpoint: Theta*, the follower (0.15 m / 0.15 rad), replans, stuck timeout.
  GoalNavigatorOptions navigation;
  ObjectSearchOptions unknown_search;  // The search of search_unknown.

  // Throws std::invalid_argument naming the first field (or part) out of range.
  void validate() const;
};

}  // namespace vlpg

#endif  // VLPG_CORE_NAV_MISSION_OPTIONS_H_
