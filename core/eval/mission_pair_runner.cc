#include "core/eval/mission_pair_runner.h"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <unordered_set>
#include <utility>
#include <vector>

#include "core/eval/ground_truth.h"
#include "core/options/option_checks.h"
#include "core/perception/query_prompt.h"
#include "core/sim/column_camera.h"

namespace vlpg {
namespace {

// The first mission's views as `serve` offers them (GraphService::insert_view): every
// node_period_s, the robot's frame embedded, reviewed under eq. 2 and, with upkeep, the stale
// rule for the mission's object; applied to 'graph' in memory (no odometry edges: queries read
// none).
class ViewOffering {
 public:
  ViewOffering(PoseGraph& graph, const FrameEmbedding& embed, const OccupancyGrid& map,
               const ViewpointQueryOptions& query, const TextQuery& text,
               const MissionPairOptions& options, bool upkeep)
      : graph_(graph),
        embed_(embed),
        stale_(map, query.fov, options.upkeep),
        logit_scale_(query.logit_scale),
        text_(text),
        options_(options),
        upkeep_(upkeep) {
    for (const Node& n : graph_.nodes()) next_id_ = std::max(next_id_, n.id + 1);
  }

  void on_cycle(const SimulatedRobot& robot, const MissionController& controller) {
    if (robot.now_s() + 1e-9 < next_offer_s_) return;
    next_offer_s_ = robot.now_s() + options_.node_period_s;
    const std::optional<CameraFrame> frame = robot.latest_frame();
    const std::optional<std::vector<float>> embedding = frame ? embed_(*frame) : std::nullopt;
    if (!embedding) return;
    const NodeInput input{frame->stamp_s, frame->camera_pose, *embedding};
    const MissionView seen{text_, logit_scale_, controller.last_detection().has_value()};
    const ViewReview review =
        review_view(graph_, input, upkeep_ ? &stale_ : nullptr, upkeep_ ? &seen : nullptr);
    if (!review.insert.inserted()) return;
    graph_.add_node(input, next_id_++);
    ++views_added_;
    for (const NodeId id : review.retired) {
      graph_.remove_node(id);
      retired_.push_back(id);
    }
  }

  int views_added() const { return views_added_; }
  const std::vector<NodeId>& retired() const { return retired_; }

 private:
  PoseGraph& graph_;
  const FrameEmbedding& embed_;
  StaleViews stale_;  // One mission: what it saw without its object.
  double logit_scale_;
  TextQuery text_;
  const MissionPairOptions& options_;
  bool upkeep_;
  NodeId next_id_ = 1;
  double next_offer_s_ = 0.0;
  int views_added_ = 0;
  std::vector<NodeId> retired_;
};

}  // namespace

void MissionPairOptions::validate() const {
  const OptionChecks checks("MissionPairOptions");
  checks.positive(node_period_s, "node_period_s");
  upkeep.validate();
}

MissionPairRunner::MissionPairRunner(const World& world, std::string world_name,
                                     const PoseGraph& graph, const Encoder& encoder,
                                     const FrameEmbedding& embed, const Pose2& nominal_start,
                                     const EpisodeRunnerOptions& episodes,
                                     const MissionPairOptions& options,
                                     std::shared_ptr<const Detector> frame_detector)
    : world_(world),
      world_name_(std::move(world_name)),
      graph_(graph),
      encoder_(encoder),
      embed_(embed),
      nominal_start_(nominal_start),
      episodes_(episodes),
      options_(options),
      frame_detector_(std::move(frame_detector)),
      first_runner_(world_, world_name_, graph_, encoder_, nominal_start_, episodes_,
                    frame_detector_) {
  options_.validate();
  if (!embed_) throw std::invalid_argument("MissionPairRunner: embed is empty");
}

std::pair<MissionPairRecord, MissionPairRecord> MissionPairRunner::run(
    const EpisodeSpec& spec) const {
  if (spec.method == EvalMethod::kFrontier) {
    throw std::invalid_argument("MissionPairRunner: the frontier baseline reads no graph");
  }
  const Scenario scenario = first_runner_.scenario_for(spec);
  return {run_arm(spec, scenario, false), run_arm(spec, scenario, true)};
}

MissionPairRecord MissionPairRunner::run_arm(const EpisodeSpec& spec, const Scenario& scenario,
                                             bool upkeep) const {
  const std::vector<float> object = encoder_.encode_text(object_prompt(spec.object));
  const std::vector<float> other = encoder_.encode_text(other_prompt());
  const TextQuery text{encoder_.id(), object, other};
  PoseGraph graph = graph_;
  ViewOffering views(graph, embed_, world_.map, episodes_.mission.query, text, options_, upkeep);
  MissionPairRecord r;
  r.upkeep = upkeep;
  r.first = first_runner_.run(
      spec, scenario, [&views](const SimulatedRobot& robot, const MissionController& controller) {
        views.on_cycle(robot, controller);
      });
  const EpisodeRunner second(world_, world_name_, graph, encoder_, nominal_start_, episodes_,
                             frame_detector_);
  r.second = second.run(spec, scenario, {});
  r.views_added = views.views_added();
  r.retired = static_cast<int>(views.retired().size());

  // What the retirements did, by the ground truth of the world before and after the change.
  const ColumnCamera before(world_, episodes_.robot.camera);
  const ColumnCamera now(scenario.world, episodes_.robot.camera);
  const auto shows = [&](const World& w, const ColumnCamera& camera, const Pose2& pose) {
    return score_end_pose(w, camera, pose, spec.object, episodes_.ground_truth).success;
  };
  const std::unordered_set<NodeId> retired(views.retired().begin(), views.retired().end());
  const double logit_scale = episodes_.mission.query.logit_scale;
  for (const Node& n : graph_.nodes()) {
    const bool was_retired = retired.contains(n.id);
    const bool showed =
        object_probability(graph_, n.id, text, logit_scale) >= options_.upkeep.shown_probability;
    if (!was_retired && !showed) continue;
    const bool showing = shows(scenario.world, now, n.pose);
    if (was_retired && showing) ++r.retired_showing;
    if (!showed || showing || !shows(world_, before, n.pose)) continue;
    ++r.stale;
    if (was_retired) ++r.stale_retired;
  }
  return r;
}

}  // namespace vlpg
