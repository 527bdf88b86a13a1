#include "core/planning/local/rollout.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "core/geometry/angle.h"

namespace vlpg {
namespace {

TEST(RolloutTest, SamplesTheHorizonWithinTheLimits) {
  const RolloutOptions options;
  const UnicycleLimits limits;
  const UnicycleState start{{1.0, 1.0, 0.3}, 0.2, -0.4};
  Trajectory trajectory;
  rollout(start, {3.0, 2.0, kPi / 2}, 0.5, {}, limits, options, &trajectory);
  ASSERT_EQ(trajectory.size(), options.steps() + 1);
  EXPECT_EQ(trajectory.front().pose, start.pose);
  EXPECT_NEAR(trajectory.back().t_s, options.horizon_s, 1e-9);
  double v = start.v_mps;
  double w = start.w_radps;
  for (std::size_t k = 0; k + 1 < trajectory.size(); ++k) {
    const TrajectorySample& s = trajectory[k];
    EXPECT_NEAR(s.t_s, static_cast<double>(k) * options.dt_s, 1e-9);
    EXPECT_LE(s.v_mps, limits.v_max_mps + 1e-12);
    EXPECT_LE(std::abs(s.w_radps), limits.w_max_radps + 1e-12);
    EXPECT_LE(std::abs(s.v_mps - v), limits.a_max_mps2 * options.dt_s + 1e-12);
    EXPECT_LE(std::abs(s.w_radps - w), limits.alpha_max_radps2 * options.dt_s + 1e-12);
    v = s.v_mps;
    w = s.w_radps;
  }
}

TEST(RolloutTest, SegmentsCoverTheHorizon) {
  EXPECT_EQ(segment_boundary(40, 4, 0), 0u);
  EXPECT_EQ(segment_boundary(40, 4, 1), 10u);
  EXPECT_EQ(segment_boundary(40, 4, 4), 40u);
  EXPECT_EQ(segment_boundary(10, 3, 3), 10u);
}

TEST(RolloutTest, ValidateNamesTheField) {
  RolloutOptions options;
  options.horizon_s = 4.05;
  try {
    options.validate();
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("horizon_s"), std::string::npos) << e.what();
  }
  options = {};
  options.segments = 0;
  EXPECT_THROW(options.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace vlpg
