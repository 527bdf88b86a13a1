#include "server/service/stale_view_calibration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <numbers>
#include <random>

#include "core/perception/clip/clip_encoder.h"
#include "core/sim/perturbation.h"
#include "core/sim/sim_encoder.h"
#include "core/sim/sim_frame_embedding.h"
#include "server/cli/perception_options.h"
#include "server/world/world_json.h"

namespace vlpg::server {
namespace {

const World& house() {
  static const World world =
      load_world(std::string(VLPG_SOURCE_DIR) + "/server/worlds/two_bedroom_house");
  return world;
}

std::size_t index_of(const World& world, const std::string& name) {
  for (std::size_t i = 0; i < world.objects.size(); ++i) {
    if (world.objects[i].name == name) return i;
  }
  throw std::runtime_error("no " + name);
}

// The house with the sofa and the coffee table moved 1.2 m (as docs/robot_link.md measured).
World moved_house() {
  World w = displace_object(house(), index_of(house(), "sofa_1"), {0.0, 1.2});
  return displace_object(std::move(w), index_of(w, "coffee_table_1"), {0.0, 1.2});
}

double cosine(const std::vector<float>& a, const std::vector<float>& b) {
  double dot = 0.0, na = 0.0, nb = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    dot += double{a[i]} * b[i];
    na += double{a[i]} * a[i];
    nb += double{b[i]} * b[i];
  }
  return dot / std::sqrt(na * nb);
}

std::optional<std::vector<float>> embed_at(const World& world, const Pose2& pose,
                                           const FrameEmbedding& embed, std::uint64_t sequence) {
  try {
    std::optional<CameraFrame> frame = SimulatedRobot(world, pose, {}).latest_frame();
    frame->sequence = sequence;
    return embed(*frame);
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
}

// Share of same-place pairs looking at the coffee table (stored: the house as it was; fresh:
// 'fresh_world') whose similarity is below 'threshold'.
double share_below(const World& fresh_world, const FrameEmbedding& embed, double threshold,
                   const StaleViewOptions& rule) {
  const Eigen::Vector2d table(2.6, 2.8);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int below = 0, pairs = 0;
  std::uint64_t sequence = 1000;
  for (int i = 0; i < 300 && pairs < 40; ++i) {
    const double bearing = 2.0 * std::numbers::pi * unit(rng), range = 1.5 + 1.5 * unit(rng);
    const Pose2 a{table.x() + range * std::cos(bearing), table.y() + range * std::sin(bearing),
                  bearing + std::numbers::pi};
    const double r = rule.same_place_radius_m * std::sqrt(unit(rng)), d = 6.3 * unit(rng);
    const Pose2 b{a.x + r * std::cos(d), a.y + r * std::sin(d),
                  a.theta + (2.0 * unit(rng) - 1.0) * rule.same_place_heading_rad};
    const auto ea = embed_at(house(), a, embed, sequence++);
    const auto eb = embed_at(fresh_world, b, embed, sequence++);
    if (!ea || !eb) continue;
    ++pairs;
    below += cosine(*ea, *eb) < threshold ? 1 : 0;
  }
  return pairs == 0 ? 0.0 : static_cast<double>(below) / pairs;
}

// The rule at 0.1 m and 5 degrees, its threshold the 5% quantile of an unchanged house's
// same-place pairs less 0.02: few unchanged views of the living room fall below it, more of the
// views whose sofa and coffee table moved do, but most of those stay above (docs/robot_link.md:
// why retire_stale_views stays off).
void expect_calibrated(const char* name, const FrameEmbedding& embed) {
  StaleViewOptions rule;
  rule.same_place_radius_m = 0.1;
  rule.same_place_heading_rad = 5.0 * std::numbers::pi / 180.0;
  StaleViewCalibrationOptions options;
  options.pairs = 80;
  options.quantile = 0.05;
  const StaleViewCalibration c = calibrate_stale_similarity(house(), embed, {}, rule, options);
  const double unchanged = share_below(house(), embed, c.stale_similarity, rule);
  const double moved = share_below(moved_house(), embed, c.stale_similarity, rule);
  std::cout << name << ": " << c.pairs << " pairs, min " << c.min_similarity << ", q05 "
            << c.quantile_similarity << ", threshold " << c.stale_similarity
            << "; below it: unchanged " << unchanged << ", moved " << moved << "\n";
  EXPECT_EQ(c.pairs, options.pairs);
  EXPECT_LE(c.min_similarity, c.quantile_similarity);
  EXPECT_NEAR(c.stale_similarity, c.quantile_similarity - options.margin, 1e-12);
  EXPECT_LE(unchanged, 0.05) << name;
  EXPECT_GT(moved, unchanged + 0.1) << name;
}

TEST(StaleViewCalibrationTest, RejectsBadOptions) {
  StaleViewCalibrationOptions o;
  o.quantile = 0.5;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o = {};
  o.pairs = 5;
  EXPECT_THROW(o.validate(), std::invalid_argument);
}

TEST(StaleViewCalibrationTest, SimulatedEncoder) {
  const SimEncoder encoder(house().objects, {});
  expect_calibrated("sim", sim_view_embedding(encoder, 7));
}

TEST(StaleViewCalibrationTest, ShippedClip) {
  PerceptionOptions po;
  po.kind = "clip";
  const Perception p = make_perception(po, house().objects);
  expect_calibrated("clip", pixel_embedding(*p.encoder));
}

}  // namespace
}  // namespace vlpg::server
