#ifndef VLPG_CORE_EVAL_EPISODE_RECORD_H_
#define VLPG_CORE_EVAL_EPISODE_RECORD_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/search/probability_map_snapshot.h"

namespace vlpg {

// What one evaluation episode did and how it scored (paper Sec. V).
struct EpisodeRecord {
  std::string world;   // World folder name.
  std::string method;  // "frontier", "vlpg", "vlpg_centering", "vlpg_nav", "vlpg_nav_fallback".
  std::string object;  // The queried object phrase, e.g. "oven".
  std::string
      perturbation;  // "nominal", "occluded", "displaced", "localization_noise", "random_start".
  std::uint64_t seed = 0;  // Seeds everything random in the episode.

  // Ground truth at the end pose: an instance of the object is inside the camera FOV, unoccluded
  // (raycast) and within range (docs/architecture.md, "Choices the paper leaves open").
  bool success = false;
  // "succeeded" ('success'), "wrong_object" (the mission claimed success, the truth disagrees),
  // or the mission's failure: "not_found", "unreachable", "timeout", "canceled", "no_graph",
  // "interrupted".
  std::string outcome;
  // |bbox centre column - W/2| of the last detection at the end pose, pixels (paper Table I);
  // unset when the detector saw nothing there.
  std::optional<double> pixel_error_px;
  // Angle between the robot's heading and the line of sight from the robot to the centre of the
  // nearest visible instance (else the nearest instance), degrees in [0, 180] (paper Table II).
  double angular_error_deg = 180.0;
  double sae_term = 0.0;  // S_i * exp(-(dtheta / 90 deg)^2), the summand of paper eq. 8.

  double path_length_m = 0.0;  // Driven by the true pose, m.
  double sim_time_s = 0.0;     // Simulated seconds from the query to the end.
  double wall_time_s = 0.0;    // Real seconds the episode took to simulate.
  int replans = 0;             // Local-search viewpoints planned (paper Sec. IV-B).
  // Simulated seconds from the first local search (Sec. IV-B) to the end: the time the initial
  // viewpoint did not save; 0 when the mission needed none.
  double local_search_s = 0.0;
  int clusters_tried = 0;  // VLPG clusters visited (> 1 only with the next-cluster fallback).

  Pose2 start;                    // True start pose.
  Pose2 final_pose;               // True end pose.
  std::vector<Pose2> trajectory;  // True poses, one per control cycle (may be decimated).
  std::vector<Pose2> viewpoints;  // Goals chosen, in order: initial viewpoint, then replans.
  std::vector<Pose2> objects;     // Centres of the queried object's instances (heading unused).
  std::optional<ProbabilityMapSnapshot> probability_map;  // The last local search's map.
};

}  // namespace vlpg

#endif  // VLPG_CORE_EVAL_EPISODE_RECORD_H_
