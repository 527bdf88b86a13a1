#include "server/service/stale_view_calibration.h"

#include <gtest/gtest.h>

#include <iostream>
#include <memory>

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

// The house with the sofa and the coffee table moved 1.2 m.
World moved_house() {
  World w = displace_object(house(), index_of(house(), "sofa_1"), {0.0, 1.2});
  return displace_object(std::move(w), index_of(w, "coffee_table_1"), {0.0, 1.2});
}

// The rule on revisits of 'object' within the missions' goal tolerance, looking around: none of
// an unchanged house's stored views is called stale (docs/robot_link.md prints these figures).
void expect_calibrated(const char* name, const Encoder& encoder, const FrameEmbedding& embed) {
  StaleViewCalibrationOptions options;
  options.pairs = 40;
  const ViewpointQueryOptions query;
  for (const char* object : {"coffee table", "television", "sofa"}) {
    const StaleViewCalibration c =
        calibrate_stale_views(house(), house(), object, encoder, embed, {}, query, {}, options);
    std::cout << name << " unchanged " << object << ": " << c.stale << " of " << c.pairs
              << " stale\n";
    EXPECT_EQ(c.pairs, options.pairs);
    EXPECT_EQ(c.stale, 0) << name << " " << object;
  }
  const StaleViewCalibration moved = calibrate_stale_views(house(), moved_house(), "coffee table",
                                                           encoder, embed, {}, query, {}, options);
  // Moved 1.2 m the table mostly stays in these views (p stays high): printed, not bounded.
  std::cout << name << " moved coffee table: " << moved.stale << " of " << moved.pairs
            << " stale\n";
  EXPECT_EQ(moved.pairs, options.pairs);
}

TEST(StaleViewCalibrationTest, RejectsBadOptions) {
  StaleViewCalibrationOptions o;
  o.heading_rad = 0.0;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o = {};
  o.pairs = 5;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o = {};
  o.max_range_m = 0.5;  // Below min_range_m.
  EXPECT_THROW(o.validate(), std::invalid_argument);
}

TEST(StaleViewCalibrationTest, SimulatedEncoder) {
  const SimEncoder encoder(house().objects, {});
  expect_calibrated("sim", encoder, sim_view_embedding(encoder, 7));
}

TEST(StaleViewCalibrationTest, ShippedClip) {
  PerceptionOptions po;
  po.kind = "clip";
  const Perception p = make_perception(po, house().objects);
  expect_calibrated("clip", *p.encoder, pixel_embedding(*p.encoder));
}

}  // namespace
}  // namespace vlpg::server
