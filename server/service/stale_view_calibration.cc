#include "server/service/stale_view_calibration.h"

#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <stdexcept>
#include <vector>

#include "core/eval/ground_truth.h"
#include "core/options/option_checks.h"
#include "core/perception/query_prompt.h"

namespace vlpg::server {
namespace {

constexpr int kMinPairs = 10;

// The embedding of the view from 'pose' (frame sequence 'sequence': the simulated encoder's
// noise draw), nullopt when a robot cannot stand there or the frame embeds to nothing.
std::optional<std::vector<float>> view_at(const World& world, const Pose2& pose,
                                          const SimulatedRobotOptions& robot,
                                          const FrameEmbedding& embed, std::uint64_t sequence) {
  std::optional<CameraFrame> frame;
  try {
    frame = SimulatedRobot(world, pose, robot).latest_frame();
  } catch (const std::invalid_argument&) {
    return std::nullopt;  // In collision.
  }
  if (!frame) return std::nullopt;
  frame->sequence = sequence;
  return embed(*frame);
}

}  // namespace

void StaleViewCalibrationOptions::validate() const {
  const OptionChecks checks("StaleViewCalibrationOptions");
  checks.require(pairs >= kMinPairs, "pairs", pairs, ">= 10");
  checks.positive(radius_m, "radius_m");
  checks.require(heading_rad > 0.0 && heading_rad <= std::numbers::pi, "heading_rad", heading_rad,
                 "in (0, pi]");
  checks.positive(min_range_m, "min_range_m");
  checks.require(max_range_m >= min_range_m && std::isfinite(max_range_m), "max_range_m",
                 max_range_m, ">= min_range_m");
  checks.require(aim_rad >= 0.0 && aim_rad <= std::numbers::pi, "aim_rad", aim_rad, "in [0, pi]");
  checks.require(look_rad >= 0.0 && look_rad <= std::numbers::pi, "look_rad", look_rad,
                 "in [0, pi]");
  checks.require(max_attempts >= pairs, "max_attempts", max_attempts, ">= pairs");
}

StaleViewCalibration calibrate_stale_views(const World& stored_world, const World& fresh_world,
                                           const std::string& object, const Encoder& encoder,
                                           const FrameEmbedding& embed,
                                           const SimulatedRobotOptions& robot,
                                           const ViewpointQueryOptions& query,
                                           const StaleViewOptions& rule,
                                           const StaleViewCalibrationOptions& options) {
  options.validate();
  rule.validate();
  const std::vector<Pose2> instances = instance_centers(stored_world, object);
  if (instances.empty()) throw std::runtime_error("stale-view calibration: no " + object);
  const std::vector<float> object_prompt = encoder.encode_text(vlpg::object_prompt(object));
  const std::vector<float> other = encoder.encode_text(other_prompt());
  const MissionView mission{{encoder.id(), object_prompt, other}, query.logit_scale, false};
  PoseGraphOptions graph_options;
  graph_options.encoder_id = encoder.id();
  graph_options.dim = encoder.dim();
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  StaleViewCalibration c;
  std::uint64_t sequence = 0;
  for (int attempt = 0; attempt < options.max_attempts && c.pairs < options.pairs; ++attempt) {
    const Pose2& at = instances[static_cast<std::size_t>(attempt) % instances.size()];
    const double range =
        options.min_range_m + (options.max_range_m - options.min_range_m) * unit(rng);
    const double bearing = 2.0 * std::numbers::pi * unit(rng);
    const Pose2 a{at.x + range * std::cos(bearing), at.y + range * std::sin(bearing),
                  bearing + std::numbers::pi + (2.0 * unit(rng) - 1.0) * options.aim_rad};
    const auto stored = view_at(stored_world, a, robot, embed, sequence++);
    if (!stored) continue;
    PoseGraph graph(graph_options);
    const NodeId id = graph.add_node({0.0, a, *stored});
    if (object_probability(graph, id, mission.text, query.logit_scale) < rule.shown_probability) {
      continue;  // The view does not show the object: nothing a revisit could find stale.
    }
    // Uniform over the disc of the revisit radius, the heading within its tolerance.
    const double r = options.radius_m * std::sqrt(unit(rng));
    const double d = 2.0 * std::numbers::pi * unit(rng);
    const Pose2 b{a.x + r * std::cos(d), a.y + r * std::sin(d),
                  a.theta + (2.0 * unit(rng) - 1.0) * options.heading_rad};
    StaleViews stale(fresh_world.map, query.fov, rule);  // One mission's views there.
    bool retired = false;
    bool embedded = true;
    for (const double turn : {0.0, -options.look_rad, options.look_rad}) {
      const Pose2 look{b.x, b.y, b.theta + turn};
      const auto fresh = view_at(fresh_world, look, robot, embed, sequence++);
      embedded = embedded && fresh.has_value();
      if (fresh) retired = !stale.review(graph, {1.0, look, *fresh}, mission).empty() || retired;
    }
    if (!embedded) continue;
    ++c.pairs;
    c.stale += retired ? 1 : 0;
  }
  if (c.pairs < kMinPairs) {
    throw std::runtime_error("stale-view calibration: only " + std::to_string(c.pairs) +
                             " revisit pairs of " + object);
  }
  return c;
}

}  // namespace vlpg::server
