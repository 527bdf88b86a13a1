#ifndef VLPG_CORE_EVAL_SCENARIO_H_
#define VLPG_CORE_EVAL_SCENARIO_H_

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "core/geometry/pose2.h"
#include "core/sim/perturbation.h"
#include "core/sim/world.h"

namespace vlpg {

// The perturbations of the evaluation (docs/evaluation.md; paper Sec. I: occlusion,
// displacement, localization error), applied after the VLPG was built.
enum class Perturbation { kNominal, kOccluded, kDisplaced, kLocalizationNoise, kRandomStart };

std::string_view to_string(Perturbation perturbation);
// Parses a name of to_string(); nullopt for anything else.
std::optional<Perturbation> parse_perturbation(std::string_view name);

struct ScenarioOptions {
  OccluderOptions occluder;               // The box put on the initial viewpoint's sight line.
  double occluder_fraction = 0.5;         // ... this far from the viewpoint to the object, (0, 1).
  double displace_min_m = 0.5;            // Displacement distance range, m (docs/evaluation.md).
  double displace_max_m = 1.5;            // m, >= displace_min_m.
  double start_sigma_xy_m = 0.15;         // Localization noise: start estimate error, m.
  double start_sigma_theta_rad = 0.08;    // ... and heading error, rad.
  double odometry_relative_sigma = 0.05;  // ... and relative speed / turn-rate odometry error.
  double odometry_xy_sigma_m = 0.002;     // ... and drift per 0.1 s step, m.
  double odometry_theta_sigma_rad = 0.002;  // ... and heading drift per step, rad.
  double clearance_m = 0.4;                 // Free radius around a (random) start, m.
  int max_tries = 200;                      // Random draws before a scenario gives up, >= 1.

  // Throws std::invalid_argument naming the first field out of range.
  void validate() const;
};

// One episode's world as the robot finds it.
struct Scenario {
  World world;            // The perturbed world.
  Pose2 start;            // True start pose.
  Pose2 estimate_offset;  // Localization bias, see SimulatedRobotOptions::estimate_offset.
  double odometry_relative_sigma = 0.0;  // SimRobotOptions noise, see ScenarioOptions.
  double odometry_xy_sigma_m = 0.0;
  double odometry_theta_sigma_rad = 0.0;
  std::string note;  // What was changed, one line.
};

// The perturbation cannot be applied (e.g. the sight line is too short for an occluder).
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Builds the scenario of 'perturbation' for the instance 'target' (index into world.objects)
// seen from the nominal initial 'viewpoint', from 'nominal_start'; 'seed' makes every draw.
// Throws ScenarioError when no valid perturbation is found within options.max_tries.
Scenario make_scenario(const World& world, Perturbation perturbation, std::size_t target,
                       const Pose2& viewpoint, const Pose2& nominal_start, std::uint64_t seed,
                       const ScenarioOptions& options, double robot_radius_m);

}  // namespace vlpg

#endif  // VLPG_CORE_EVAL_SCENARIO_H_
