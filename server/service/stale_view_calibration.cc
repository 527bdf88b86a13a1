#include "server/service/stale_view_calibration.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <stdexcept>
#include <vector>

#include "core/options/option_checks.h"

namespace vlpg::server {
namespace {

constexpr int kMinPairs = 10;

double cosine(const std::vector<float>& a, const std::vector<float>& b) {
  double dot = 0.0, na = 0.0, nb = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    dot += static_cast<double>(a[i]) * b[i];
    na += static_cast<double>(a[i]) * a[i];
    nb += static_cast<double>(b[i]) * b[i];
  }
  return dot / std::sqrt(na * nb);
}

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
  checks.require(quantile > 0.0 && quantile < 0.5, "quantile", quantile, "in (0, 0.5)");
  checks.require(std::isfinite(margin) && margin >= 0.0, "margin", margin, ">= 0");
  checks.require(max_attempts >= pairs, "max_attempts", max_attempts, ">= pairs");
}

StaleViewCalibration calibrate_stale_similarity(const World& world, const FrameEmbedding& embed,
                                                const SimulatedRobotOptions& robot,
                                                const StaleViewOptions& rule,
                                                const StaleViewCalibrationOptions& options) {
  options.validate();
  rule.validate();
  const OccupancyGrid& map = world.map;
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto x_at = [&](double u) { return map.origin().x + u * map.width() * map.resolution(); };
  const auto y_at = [&](double u) { return map.origin().y + u * map.height() * map.resolution(); };
  std::vector<double> similarities;
  std::uint64_t sequence = 0;
  for (int attempt = 0;
       attempt < options.max_attempts && static_cast<int>(similarities.size()) < options.pairs;
       ++attempt) {
    const Pose2 a{x_at(unit(rng)), y_at(unit(rng)), (2.0 * unit(rng) - 1.0) * std::numbers::pi};
    const std::optional<CellIndex> cell = map.world_to_cell(a.translation());
    if (!cell || !map.is_free(*cell)) continue;
    // Uniform over the disc of the rule's radius, the heading within its tolerance.
    const double r = rule.same_place_radius_m * std::sqrt(unit(rng));
    const double bearing = 2.0 * std::numbers::pi * unit(rng);
    const Pose2 b{a.x + r * std::cos(bearing), a.y + r * std::sin(bearing),
                  a.theta + (2.0 * unit(rng) - 1.0) * rule.same_place_heading_rad};
    const auto ea = view_at(world, a, robot, embed, sequence++);
    if (!ea) continue;
    const auto eb = view_at(world, b, robot, embed, sequence++);
    if (!eb) continue;
    similarities.push_back(cosine(*ea, *eb));
  }
  if (static_cast<int>(similarities.size()) < kMinPairs) {
    throw std::runtime_error("stale-view calibration: only " + std::to_string(similarities.size()) +
                             " view pairs embedded");
  }
  std::sort(similarities.begin(), similarities.end());
  StaleViewCalibration c;
  c.pairs = static_cast<int>(similarities.size());
  c.min_similarity = similarities.front();
  const auto at =
      static_cast<std::size_t>(options.quantile * static_cast<double>(similarities.size() - 1));
  c.quantile_similarity = similarities[at];
  c.stale_similarity = std::clamp(c.quantile_similarity - options.margin, -0.999, 0.999);
  return c;
}

}  // namespace vlpg::server
