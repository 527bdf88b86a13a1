#ifndef VLPG_CORE_EVAL_MISSION_PAIR_RUNNER_H_
#define VLPG_CORE_EVAL_MISSION_PAIR_RUNNER_H_

#include <memory>
#include <string>

#include "core/eval/episode_record.h"
#include "core/eval/episode_runner.h"
#include "core/graph/stale_views.h"
#include "core/perception/frame_embedding.h"

namespace vlpg {

struct MissionPairOptions {
  // A mission's view is offered to the graph this often, robot time, s, > 0 (as `serve`'s
  // MissionServiceOptions::node_period_s).
  double node_period_s = 1.0;
  StaleViewOptions upkeep;  // The rule of the upkeep arm ('enabled' is the arm's).

  // Throws std::invalid_argument naming the first field out of range.
  void validate() const;
};

// What one arm of a mission pair did: two missions for one object from one start in one
// perturbed world, the first one's views offered to (a copy of) the graph as `serve` offers a
// mission's views, with or without graph upkeep, the second one on the graph so changed.
struct MissionPairRecord {
  bool upkeep = false;
  EpisodeRecord first;
  EpisodeRecord second;
  int views_added = 0;  // Nodes the first mission's views added.
  int retired = 0;      // Nodes they retired.
  // Of those, nodes from whose pose the object is in view in the world as it now is (a
  // retirement that lost a good view).
  int retired_showing = 0;
  // Nodes of the graph that scored p(object) >= upkeep.shown_probability, showed the object in
  // the world as the graph was built and do not show it now (stale), and how many were retired.
  int stale = 0;
  int stale_retired = 0;
};

// Runs mission pairs (EpisodeRunner's missions and scenarios, reused) on a graph built
// beforehand: for one spec both arms meet the same world, start and noise, and their first
// missions are identical (each runs on the graph as built; its views change only the arm's copy).
// run() is const and keeps no state, so threads may share a runner.
class MissionPairRunner {
 public:
  // Keeps references to 'world', 'graph', 'encoder' and 'embed' (the graph's encoding of a
  // robot's frame; thread-safe), which must outlive the runner; the rest as EpisodeRunner.
  MissionPairRunner(const World& world, std::string world_name, const PoseGraph& graph,
                    const Encoder& encoder, const FrameEmbedding& embed, const Pose2& nominal_start,
                    const EpisodeRunnerOptions& episodes, const MissionPairOptions& options,
                    std::shared_ptr<const Detector> frame_detector = nullptr);

  // Both arms of 'spec' (a VLPG method): upkeep off, then on. Throws ScenarioError when the
  // perturbation cannot be applied for this object and seed, std::invalid_argument for the
  // frontier baseline (it reads no graph).
  std::pair<MissionPairRecord, MissionPairRecord> run(const EpisodeSpec& spec) const;

 private:
  MissionPairRecord run_arm(const EpisodeSpec& spec, const Scenario& scenario, bool upkeep) const;

  const World& world_;
  std::string world_name_;
  const PoseGraph& graph_;
  const Encoder& encoder_;
  const FrameEmbedding& embed_;
  Pose2 nominal_start_;
  EpisodeRunnerOptions episodes_;
  MissionPairOptions options_;
  std::shared_ptr<const Detector> frame_detector_;
  EpisodeRunner first_runner_;
};

}  // namespace vlpg

#endif  // VLPG_CORE_EVAL_MISSION_PAIR_RUNNER_H_
