#include "core/planning/local/graceful_control.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "core/geometry/angle.h"
#include "core/planning/unicycle.h"

namespace vlpg {
namespace {

TEST(GracefulControlTest, EgocentricCoordinatesRoundTrip) {
  const Pose2 robot{1.0, -2.0, 0.7};
  const Pose2 target{-0.5, 1.5, -2.5};
  const EgocentricTarget e = to_egocentric(robot, target);
  EXPECT_NEAR(e.r_m, std::hypot(1.5, 3.5), 1e-12);
  const Pose2 back = from_egocentric(robot, e);
  EXPECT_NEAR(back.x, target.x, 1e-12);
  EXPECT_NEAR(back.y, target.y, 1e-12);
  EXPECT_NEAR(angle_difference(back.theta, target.theta), 0.0, 1e-12);
}

TEST(GracefulControlTest, AlignedTargetNeedsNoTurn) {
  const GracefulControlOptions options;
  EXPECT_NEAR(graceful_curvature({2.0, 0.0, 0.0}, options), 0.0, 1e-12);
  // A target ahead that faces left is approached from the right: turn right first.
  EXPECT_LT(graceful_curvature({2.0, kPi / 2, 0.0}, options), 0.0);
}

TEST(GracefulControlTest, SpeedFallsWithCurvature) {
  const GracefulControlOptions options;
  const UnicycleCommand straight = graceful_command({}, {2.0, 0.0, 0.0}, 0.5, options);
  const UnicycleCommand turning = graceful_command({}, {2.0, 0.0, kPi / 2}, 0.5, options);
  EXPECT_NEAR(straight.v_mps, 0.5, 1e-12);
  EXPECT_LT(turning.v_mps, straight.v_mps);
}

// The closed loop of the law alone, under the unicycle limits, from starts all around the target.
TEST(GracefulControlTest, ClosedLoopConvergesToTheTargetPose) {
  const GracefulControlOptions options;
  const UnicycleLimits limits;
  const Pose2 target{0.5, -0.3, 0.4};
  constexpr double kDt = 0.05;
  for (int bearing = 0; bearing < 8; ++bearing) {
    for (int heading = 0; heading < 4; ++heading) {
      const double a = bearing * kPi / 4;
      UnicycleState state{
          {target.x + 2.0 * std::cos(a), target.y + 2.0 * std::sin(a), heading * kPi / 2 - kPi},
          0.0,
          0.0};
      for (int k = 0; k < 1200; ++k) {
        const UnicycleCommand c = limit_command(
            state, graceful_command(state.pose, target, limits.v_max_mps, options), limits, kDt);
        state = step_unicycle(state, c, kDt);
      }
      EXPECT_LT(distance(state.pose, target), 0.03)
          << "bearing " << bearing << " heading " << heading;
      EXPECT_LT(std::abs(angle_difference(state.pose.theta, target.theta)), deg_to_rad(5.0))
          << "bearing " << bearing << " heading " << heading;
    }
  }
}

TEST(GracefulControlTest, ValidateNamesTheField) {
  GracefulControlOptions options;
  options.k2 = -1.0;
  try {
    options.validate();
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("k2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vlpg
