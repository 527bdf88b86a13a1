#ifndef VLPG_CORE_EVAL_EPISODE_RUNNER_H_
#define VLPG_CORE_EVAL_EPISODE_RUNNER_H_

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "core/eval/episode_record.h"
#include "core/eval/eval_method.h"
#include "core/eval/ground_truth.h"
#include "core/eval/scenario.h"
#include "core/graph/pose_graph.h"
#include "core/nav/exploration_options.h"
#include "core/nav/mission_controller.h"
#include "core/nav/mission_options.h"
#include "core/perception/detector.h"
#include "core/perception/encoder.h"
#include "core/sim/simulated_robot.h"
#include "core/sim/world.h"

namespace vlpg {

struct EpisodeRunnerOptions {
  MissionOptions mission;           // The controller; each method switches its parts.
  SimulatedRobotOptions robot;      // Robot, camera and detector of every episode.
  ScenarioOptions scenario;         // The perturbations.
  GroundTruthOptions ground_truth;  // Success at the end pose.
  ExplorationOptions frontier;      // Baseline 1's exploration (its time limit is the mission's).
  // Baseline 1 drives to this distance from the object it detected, facing it, m, > 0.
  double approach_distance_m = 1.5;
  int trajectory_stride = 5;  // EpisodeRecord::trajectory keeps every this many poses, >= 1.

  // Throws std::invalid_argument naming the first field (or part) out of range.
  void validate() const;
};

// What an episode is: a method, a queried object, a perturbation and a seed.
struct EpisodeSpec {
  EvalMethod method = EvalMethod::kVlpgNav;
  std::string object;
  Perturbation perturbation = Perturbation::kNominal;
  std::uint64_t seed = 1;
};

// Runs evaluation episodes (paper Sec. V) in one world whose VLPG was built beforehand: builds
// the perturbed scenario (identical for every method of one object, perturbation and seed),
// runs the method with the simulated robot in simulated time until the mission ends, and
// scores the true end pose. run() is const and keeps no state, so threads may share a runner.
class EpisodeRunner {
 public:
  // Keeps references to 'world', 'graph' and 'encoder' (the graph's), which must outlive the
  // runner. With a 'frame_detector' (thread-safe) every robot detects in its painted frames
  // with it; without one, with the simulated detector in its camera views.
  EpisodeRunner(const World& world, std::string world_name, const PoseGraph& graph,
                const Encoder& encoder, const Pose2& nominal_start,
                const EpisodeRunnerOptions& options,
                std::shared_ptr<const Detector> frame_detector = nullptr);

  // Called after every control cycle of a VLPG method's mission with its robot and controller
  // (e.g. to offer the robot's views to a graph, as a service does).
  using CycleObserver =
      std::function<void(const SimulatedRobot& robot, const MissionController& controller)>;

  // Throws ScenarioError when the perturbation cannot be applied for this object and seed.
  EpisodeRecord run(const EpisodeSpec& spec) const;
  // The world 'spec' meets (the same for every method and every graph of one object,
  // perturbation and seed: run() draws it with this graph's initial viewpoint). Throws
  // ScenarioError as run() does.
  Scenario scenario_for(const EpisodeSpec& spec) const;
  // As run() in 'scenario' (from scenario_for(), maybe of a runner over another graph), with
  // 'observer' (may be empty) watching a VLPG method's mission.
  EpisodeRecord run(const EpisodeSpec& spec, const Scenario& scenario,
                    const CycleObserver& observer) const;

 private:
  struct Outcome;
  Outcome run_mission(const EpisodeSpec& spec, const Scenario& scenario,
                      const CycleObserver& observer) const;
  Outcome run_frontier(const EpisodeSpec& spec, const Scenario& scenario) const;
  SimulatedRobotOptions robot_options(const Scenario& scenario, std::uint64_t seed) const;

  const World& world_;
  std::string world_name_;
  const PoseGraph& graph_;
  const Encoder& encoder_;
  Pose2 nominal_start_;
  EpisodeRunnerOptions options_;
  std::shared_ptr<const Detector> frame_detector_;
};

}  // namespace vlpg

#endif  // VLPG_CORE_EVAL_EPISODE_RUNNER_H_
