#include "core/planning/centering/object_centering.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/geometry/angle.h"
#include "core/geometry/camera_model.h"
#include "core/map/distance_field.h"
#include "core/map/occupancy_grid.h"
#include "core/planning/centering/bbox_depth.h"
#include "core/planning/centering/image_jacobian.h"

namespace vlpg {
namespace {

// The exact unicycle motion under constant ('v', 'w') for 'dt' seconds (a circular arc).
Pose2 drive(const Pose2& p, double v, double w, double dt) {
  if (std::abs(w) < 1e-12) {
    return {p.x + v * dt * std::cos(p.theta), p.y + v * dt * std::sin(p.theta), p.theta};
  }
  const double theta = p.theta + w * dt;
  return {p.x + v / w * (std::sin(theta) - std::sin(p.theta)),
          p.y - v / w * (std::cos(theta) - std::cos(p.theta)), theta};
}

// 'steps' samples of constant ('v', 'w') from 'start' at 'dt', plus the end sample.
Trajectory constant_rollout(const Pose2& start, double v, double w, int steps, double dt) {
  Trajectory t;
  TrajectorySample s;
  s.pose = start;
  s.v_mps = v;
  s.w_radps = w;
  for (int k = 0; k <= steps; ++k) {
    t.push_back(s);
    s.pose = drive(s.pose, v, w, dt);
    s.t_s += dt;
  }
  return t;
}

double total_cost(const ProgressTerm& term, const Trajectory& t) {
  double sum = 0.0;
  for (std::size_t k = 0; k + 1 < t.size(); ++k) sum += term.segment_cost(t, k, k + 1);
  return sum;
}

// Unit weights, so that costs compare one to one with eqs. 5-7 (the defaults are tuned for the
// MPEPC planner, see centering_integration_test.cc).
ObjectCenteringOptions unit_weights() {
  ObjectCenteringOptions options;
  options.w_orient = 1.0;
  options.w_zoom = 1.0;
  return options;
}

ObjectCenteringTerm make_term(ObjectCenteringOptions options = unit_weights()) {
  return ObjectCenteringTerm(options, CameraModel(CameraOptions{}));
}

// --- Options and observations -------------------------------------------------------------

TEST(ObjectCenteringOptionsTest, RejectsEachFieldByName) {
  EXPECT_NO_THROW(ObjectCenteringOptions{}.validate());
  EXPECT_DOUBLE_EQ(ObjectCenteringOptions{}.d_max_m, CameraOptions{}.max_range_m);
  const auto expect_rejects = [](ObjectCenteringOptions o, const std::string& field) {
    try {
      o.validate();
      ADD_FAILURE() << field << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  ObjectCenteringOptions o;
  o.w_orient = -1.0;
  expect_rejects(o, "w_orient");
  o = {};
  o.w_zoom = std::numeric_limits<double>::infinity();
  expect_rejects(o, "w_zoom");
  o = {};
  o.d_thresh_m = -0.1;
  expect_rejects(o, "d_thresh_m");
  o = {};
  o.d_max_m = 0.0;
  expect_rejects(o, "d_max_m");
  EXPECT_THROW(make_term(o), std::invalid_argument);
}

TEST(ObjectCenteringTermTest, CostsNothingWithoutAnObservationAndChecksItsArguments) {
  ObjectCenteringTerm term = make_term();
  EXPECT_EQ(term.name(), "object_centering");
  const Trajectory t = constant_rollout({0, 0, 0}, 0.5, 0.5, 20, 0.1);
  EXPECT_FALSE(term.has_observation());
  EXPECT_DOUBLE_EQ(term.segment_cost(t, 0, 20), 0.0);
  EXPECT_THROW(term.segment_cost(t, 3, 3), std::out_of_range);
  EXPECT_THROW(term.segment_cost(t, 0, 21), std::out_of_range);
  EXPECT_THROW(term.set_observation({0, 0, 0}, -1.0, 2.0), std::invalid_argument);
  EXPECT_THROW(term.set_observation({0, 0, 0}, 320.0, 0.0), std::invalid_argument);
  EXPECT_THROW(term.set_observation({NAN, 0, 0}, 320.0, 2.0), std::invalid_argument);
  term.set_observation({0, 0, 0}, 100.0, 2.0);
  EXPECT_TRUE(term.has_observation());
  EXPECT_NE(term.segment_cost(t, 0, 20), 0.0);
  term.clear_observation();
  EXPECT_DOUBLE_EQ(term.segment_cost(t, 0, 20), 0.0);
}

// --- Orient and zoom ------------------------------------------------------------------------

TEST(ObjectCenteringTermTest, TurningTowardsAnOffCentreObjectIsRewarded) {
  ObjectCenteringOptions options = unit_weights();
  options.w_zoom = 0.0;  // Orient alone.
  ObjectCenteringTerm term = make_term(options);
  term.set_observation({0, 0, 0}, 100.0, 2.0);  // Left of centre: a left turn centres it.
  const double towards = total_cost(term, constant_rollout({0, 0, 0}, 0.0, 0.3, 10, 0.1));
  const double away = total_cost(term, constant_rollout({0, 0, 0}, 0.0, -0.3, 10, 0.1));
  EXPECT_LT(towards, 0.0);
  EXPECT_GT(away, 0.0);
  // J_orient telescopes: the sum over segments is c_x(end)^2 - c_x(0)^2.
  const Trajectory t = constant_rollout({0, 0, 0}, 0.2, 0.3, 10, 0.1);
  const std::vector<ObjectCenteringSample>& s = term.predict(t);
  EXPECT_NEAR(total_cost(term, t), s.back().c_x * s.back().c_x - s[0].c_x * s[0].c_x, 1e-12);
  EXPECT_NEAR(term.segment_cost(t, 0, 10), total_cost(term, t), 1e-12);
  EXPECT_NEAR(s[0].c_x, (100.0 - 320.0) / 320.0, 1e-12);
}

TEST(ObjectCenteringTermTest, ApproachingAFarObjectIsRewardedByEquationsSixAndSeven) {
  ObjectCenteringOptions options = unit_weights();
  options.w_orient = 0.0;  // Zoom alone.
  ObjectCenteringTerm term = make_term(options);
  term.set_observation({0, 0, 0}, 320.0, 3.0);  // Centred, 3 m ahead.
  const Trajectory t = constant_rollout({0, 0, 0}, 0.5, 0.0, 20, 0.1);
  // v cos(theta_c) h rho per step with d_obs = 3 - 0.05 k: rho = (d_obs - 1) / 4.
  double expected = 0.0;
  for (int k = 0; k < 20; ++k) expected -= 0.5 * 1.0 * 0.1 * (3.0 - 0.05 * k - 1.0) / 4.0;
  EXPECT_LT(total_cost(term, t), 0.0);
  EXPECT_NEAR(total_cost(term, t), expected, 1e-9);
  // The reward fades with the bearing (cos theta_c) and is zero standing still.
  term.set_observation({0, 0, 0}, 40.0, 3.0);
  EXPECT_GT(total_cost(term, t), expected);
  EXPECT_DOUBLE_EQ(total_cost(term, constant_rollout({0, 0, 0}, 0.0, 0.0, 20, 0.1)), 0.0);
}

TEST(ObjectCenteringTermTest, NoZoomRewardInsideTheThreshold) {
  ObjectCenteringTerm term = make_term();
  term.set_observation({0, 0, 0}, 320.0, 0.9);  // Centred, inside d_thresh = 1 m.
  const Trajectory t = constant_rollout({0, 0, 0}, 0.3, 0.0, 20, 0.1);
  EXPECT_DOUBLE_EQ(total_cost(term, t), 0.0);
  for (const ObjectCenteringSample& s : term.predict(t)) {
    EXPECT_DOUBLE_EQ(s.zoom_m, 0.0);
    EXPECT_DOUBLE_EQ(s.c_x, 0.0);
  }
  // Crossing the threshold: rewarded only for the part beyond it.
  term.set_observation({0, 0, 0}, 320.0, 1.2);
  const std::vector<ObjectCenteringSample>& s = term.predict(t);
  EXPECT_GT(s[0].zoom_m, 0.0);
  EXPECT_DOUBLE_EQ(s[10].zoom_m, 0.0);  // 1.2 - 0.3 m: inside.
}

TEST(ObjectCenteringTermTest, AnEarlierObservationIsCarriedToTheTrajectoryStart) {
  ObjectCenteringTerm earlier = make_term();
  ObjectCenteringTerm now = make_term();
  const Pose2 seen_from{0.0, 0.0, 0.0};
  const Pose2 start{0.3, 0.1, 0.2};  // Where the robot is when it plans.
  earlier.set_observation(seen_from, 250.0, 2.5);
  const CameraModel camera(CameraOptions{});
  const Eigen::Vector2d point = back_project(seen_from, feature_of_observation(250.0, 2.5, camera));
  const PointFeature f = project_point(start, point);
  now.set_observation(start, 320.0 + f.x * camera.focal_px(),
                      f.depth_m * std::sqrt(1.0 + f.x * f.x));
  const Trajectory t = constant_rollout(start, 0.4, 0.5, 20, 0.1);
  EXPECT_NEAR(total_cost(earlier, t), total_cost(now, t), 1e-9);
}

TEST(ObjectCenteringTermTest, CacheFollowsTheTrajectoryAndTheObservation) {
  ObjectCenteringTerm term = make_term();
  ObjectCenteringTerm fresh = make_term();
  term.set_observation({0, 0, 0}, 200.0, 3.0);
  fresh.set_observation({0, 0, 0}, 200.0, 3.0);
  // Same buffer, same first and last samples, different middle: must not reuse.
  Trajectory t = constant_rollout({0, 0, 0}, 0.3, 0.2, 20, 0.1);
  const double first = term.segment_cost(t, 0, 10);
  t[5].w_radps = -0.4;
  EXPECT_NEAR(term.segment_cost(t, 0, 10), fresh.segment_cost(t, 0, 10), 1e-15);
  EXPECT_NE(term.segment_cost(t, 0, 10), first);
  term.set_observation({0, 0, 0}, 500.0, 3.0);
  fresh.set_observation({0, 0, 0}, 500.0, 3.0);
  EXPECT_NEAR(term.segment_cost(t, 2, 7), fresh.segment_cost(t, 2, 7), 1e-15);
}

// --- Depth along the bearing ----------------------------------------------------------------

// 5 m x 5 m at 5 cm, free, with a wall filling grid column 60 (x in [3.0, 3.05) unrotated).
OccupancyGrid wall_grid(const Pose2& origin) {
  OccupancyGrid grid = OccupancyGrid::filled(100, 100, 0.05, origin, OccupancyGrid::kFree);
  for (int y = 0; y < 100; ++y) grid.set_value({60, y}, OccupancyGrid::kOccupied);
  return grid;
}

TEST(BboxDepthTest, RaycastFindsASyntheticWall) {
  const OccupancyGrid grid = wall_grid({0, 0, 0});
  const BboxDepthOptions options;
  EXPECT_NEAR(raycast_range(grid, {1.0, 2.5}, 0.0, options).value_or(-1.0), 2.0, 1e-9);
  EXPECT_NEAR(raycast_range(grid, {1.0, 2.5}, deg_to_rad(30.0), options).value_or(-1.0),
              2.0 / std::cos(deg_to_rad(30.0)), 1e-9);
  const std::optional<double> oblique = raycast_range(grid, {1.0, 4.0}, deg_to_rad(-59.0), options);
  ASSERT_TRUE(oblique.has_value());
  EXPECT_NEAR(*oblique, 2.0 / std::cos(deg_to_rad(59.0)), 1e-9);
  EXPECT_FALSE(raycast_range(grid, {1.0, 4.0}, deg_to_rad(-61.0), options));  // > 4 m.
  EXPECT_FALSE(raycast_range(grid, {1.0, 2.5}, deg_to_rad(-60.0), options));  // Leaves first.
  EXPECT_FALSE(raycast_range(grid, {1.0, 2.5}, kPi, options));
  EXPECT_DOUBLE_EQ(raycast_range(grid, {3.02, 2.5}, 1.0, options).value_or(-1.0),
                   0.0);                                         // Inside the wall.
  EXPECT_FALSE(raycast_range(grid, {-1.0, 2.5}, 0.0, options));  // Outside the grid.
  BboxDepthOptions short_range;
  short_range.max_range_m = 1.5;
  EXPECT_FALSE(raycast_range(grid, {1.0, 2.5}, 0.0, short_range));
  short_range.max_range_m = 0.0;
  EXPECT_THROW(raycast_range(grid, {1.0, 2.5}, 0.0, short_range), std::invalid_argument);
  EXPECT_THROW(raycast_range(grid, {1.0, 2.5}, NAN, options), std::invalid_argument);
}

TEST(BboxDepthTest, RotatedGridsAndUnknownCells) {
  const Pose2 origin{-1.0, 2.0, 0.5};
  OccupancyGrid grid = wall_grid(origin);
  const Eigen::Vector2d camera = origin.transform_point({20.5 * 0.05, 50.5 * 0.05});
  EXPECT_NEAR(raycast_range(grid, camera, 0.5, {}).value_or(-1.0), (60 - 20.5) * 0.05, 1e-9);
  grid.set_value({40, 50}, OccupancyGrid::kUnknown);
  EXPECT_NEAR(raycast_range(grid, camera, 0.5, {}).value_or(-1.0), (60 - 20.5) * 0.05, 1e-9);
  BboxDepthOptions blocking;
  blocking.unknown_blocks = true;
  EXPECT_NEAR(raycast_range(grid, camera, 0.5, blocking).value_or(-1.0), (40 - 20.5) * 0.05, 1e-9);
}

TEST(BboxDepthTest, BboxRangeFollowsTheColumnsBearing) {
  const OccupancyGrid grid = wall_grid({0, 0, 0});
  const CameraModel camera(CameraOptions{});
  const Pose2 pose{1.0, 2.5, 0.2};
  const double u = *camera.column_of_bearing(-0.5);  // Right of centre.
  const double expected = 2.0 / std::cos(0.2 - 0.5);
  EXPECT_NEAR(bbox_range(grid, pose, u, camera).value_or(-1.0), expected, 1e-9);
  EXPECT_FALSE(bbox_range(grid, {1.0, 2.5, kPi}, 320.0, camera));
}

// --- Closed loop ----------------------------------------------------------------------------

// An 8 m x 6 m room at 5 cm with walls, the target (a 20 cm block centred at (6, 3)) and a
// 30 cm pillar at (4, 2.25) next to the path that the first start would otherwise take.
struct Room {
  OccupancyGrid grid = OccupancyGrid::filled(160, 120, 0.05, {0, 0, 0}, OccupancyGrid::kFree);
  Eigen::Vector2d object{6.0, 3.0};

  Room() {
    for (int y = 0; y < 120; ++y) {
      for (int x = 0; x < 160; ++x) {
        const bool wall = x < 2 || y < 2 || x >= 158 || y >= 118;
        const bool block = x >= 118 && x < 122 && y >= 58 && y < 62;
        const bool pillar = x >= 77 && x < 83 && y >= 42 && y < 48;
        if (wall || block || pillar) grid.set_value({x, y}, OccupancyGrid::kOccupied);
      }
    }
  }
};

constexpr double kRobotRadiusM = 0.25;
constexpr double kControlPeriodS = 0.1;
constexpr int kHorizonSteps = 20;  // 2 s.

struct Observation {
  double u_px = 0.0;     // Column of the box centre.
  double range_m = 0.0;  // Range along it to the object surface on the map.
};

// Bearing-only synthetic detector: the exact projection of the object centre, the range from
// the map along its column. Sets (or clears) the term's observation and returns it.
std::optional<Observation> observe(const Room& room, const CameraModel& camera, const Pose2& pose,
                                   ObjectCenteringTerm& term) {
  const Eigen::Vector2d local = pose.inverse().transform_point(room.object);
  const std::optional<double> u = camera.column_of_bearing(std::atan2(local.y(), local.x()));
  const std::optional<double> range =
      u ? bbox_range(room.grid, pose, *u, camera) : std::optional<double>();
  if (!range) {
    term.clear_observation();
    return std::nullopt;
  }
  term.set_observation(pose, *u, *range);
  return Observation{*u, *range};
}

// The best constant (v, w) over a grid within the unicycle limits (v in [0, 0.5] m/s by 0.05,
// w in [-1.5, 1.5] rad/s by 0.02, finer near 0), scored by the term plus a collision penalty
// and a control effort that breaks ties towards standing still.
Eigen::Vector2d best_command(const ObjectCenteringTerm& term, const DistanceField& field,
                             const Pose2& pose) {
  constexpr double kCollisionCost = 1e3;
  constexpr double kEffortWeight = 0.05;
  std::vector<double> yaw_rates = {-0.015, -0.01, -0.005, 0.005, 0.01, 0.015};
  for (int iw = -75; iw <= 75; ++iw) yaw_rates.push_back(0.02 * iw);
  Eigen::Vector2d best(0.0, 0.0);
  double best_cost = std::numeric_limits<double>::infinity();
  for (int iv = 0; iv <= 10; ++iv) {
    for (const double w : yaw_rates) {
      const double v = 0.05 * iv;
      const Trajectory t = constant_rollout(pose, v, w, kHorizonSteps, kControlPeriodS);
      double cost = total_cost(term, t) + kEffortWeight * (v * v + 0.1 * w * w);
      for (const TrajectorySample& s : t) {
        if (field.interpolate(s.pose.translation()) < kRobotRadiusM) cost += kCollisionCost;
      }
      if (cost < best_cost) {
        best_cost = cost;
        best = {v, w};
      }
    }
  }
  return best;
}

struct ClosedLoopResult {
  bool converged = false;
  int cycles = 0;            // Until the pixel, distance and speed tolerances all held.
  double pixel_error = 0.0;  // |u - width / 2| at the end, px.
  double range_m = 0.0;      // Range to the object surface along the box centre at the end.
  double last_v_mps = 0.0;
  double max_v_after_converging_mps = 0.0;
  double min_clearance_m = std::numeric_limits<double>::infinity();
};

constexpr double kPixelTolerancePx = 20.0;
constexpr double kDistanceToleranceM = 0.15;
constexpr double kStoppedMps = 0.05;
constexpr int kMaxCycles = 400;  // 40 s.
constexpr int kHoldCycles = 30;  // After converging, run this much longer to see it stay.

ClosedLoopResult run_closed_loop(Pose2 pose) {
  const Room room;
  const DistanceField field(room.grid, {});
  const CameraModel camera(CameraOptions{});
  ObjectCenteringTerm term(unit_weights(), camera);
  const double d_thresh = term.options().d_thresh_m;
  ClosedLoopResult r;
  for (int cycle = 0; cycle < kMaxCycles; ++cycle) {
    const std::optional<Observation> seen = observe(room, camera, pose, term);
    if (!seen) break;  // Lost the object: fails below.
    const Eigen::Vector2d command = best_command(term, field, pose);
    r.pixel_error = std::abs(seen->u_px - 320.0);
    r.range_m = seen->range_m;
    r.last_v_mps = command.x();
    if (r.converged)
      r.max_v_after_converging_mps = std::max(r.max_v_after_converging_mps, command.x());
    const bool done = r.pixel_error < kPixelTolerancePx &&
                      std::abs(r.range_m - d_thresh) < kDistanceToleranceM &&
                      command.x() < kStoppedMps;
    if (done && !r.converged) {
      r.converged = true;
      r.cycles = cycle;
    }
    if (r.converged && cycle == r.cycles + kHoldCycles) break;
    pose = drive(pose, command.x(), command.y(), kControlPeriodS);
    r.min_clearance_m = std::min(r.min_clearance_m, field.interpolate(pose.translation()));
  }
  return r;
}

class ObjectCenteringClosedLoopTest : public ::testing::TestWithParam<Pose2> {};

TEST_P(ObjectCenteringClosedLoopTest, CentresTheObjectAndStopsAtTheThreshold) {
  const Pose2 start = GetParam();
  const CameraModel camera(CameraOptions{});
  const Eigen::Vector2d local = start.inverse().transform_point(Room().object);
  const double u0 = *camera.column_of_bearing(std::atan2(local.y(), local.x()));
  ASSERT_GT(std::abs(u0 - 320.0), 280.0) << "the object starts at the image edge";
  const ClosedLoopResult r = run_closed_loop(start);
  EXPECT_TRUE(r.converged) << "pixel error " << r.pixel_error << " range " << r.range_m << " v "
                           << r.last_v_mps;
  EXPECT_LT(r.cycles, 250) << "bounded time: 25 s, took " << r.cycles * kControlPeriodS << " s";
  // And it stays there to the end of the run.
  EXPECT_LT(r.pixel_error, kPixelTolerancePx);
  EXPECT_NEAR(r.range_m, ObjectCenteringOptions{}.d_thresh_m, kDistanceToleranceM);
  EXPECT_LT(r.last_v_mps, kStoppedMps);
  EXPECT_LT(r.max_v_after_converging_mps, kStoppedMps);
  EXPECT_GE(r.min_clearance_m, kRobotRadiusM) << "collided";
}

INSTANTIATE_TEST_SUITE_P(
    EdgeStarts, ObjectCenteringClosedLoopTest,
    ::testing::Values(Pose2{2.5, 3.0, deg_to_rad(-43.0)},    // Object at the left edge.
                      Pose2{2.5, 3.0, deg_to_rad(43.0)},     // At the right edge.
                      Pose2{3.5, 1.2, deg_to_rad(-7.0)},     // Left edge, off the diagonal.
                      Pose2{4.0, 5.2, deg_to_rad(-89.0)}));  // Right edge, 3 m away.

}  // namespace
}  // namespace vlpg
