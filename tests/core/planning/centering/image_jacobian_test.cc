#include "core/planning/centering/image_jacobian.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/geometry/angle.h"
#include "core/geometry/camera_model.h"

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

// A rollout from 'start' applying commands[k] = (v, w) for 'dt' seconds each.
Trajectory rollout(const Pose2& start, const std::vector<Eigen::Vector2d>& commands, double dt) {
  Trajectory t;
  TrajectorySample s;
  s.pose = start;
  for (const Eigen::Vector2d& c : commands) {
    s.v_mps = c.x();
    s.w_radps = c.y();
    t.push_back(s);
    s.pose = drive(s.pose, c.x(), c.y(), dt);
    s.t_s += dt;
  }
  s.v_mps = 0.0;
  s.w_radps = 0.0;
  t.push_back(s);
  return t;
}

TEST(ImageJacobianTest, ALeftTurnMovesFeaturesRightAndForwardMotionSpreadsThem) {
  const PointFeature centre{0.0, 2.0};
  EXPECT_GT(point_feature_rate(centre, 0.0, 0.5).x, 0.0);  // Turning left: feature to the right.
  EXPECT_DOUBLE_EQ(point_feature_rate(centre, 0.0, 0.5).x, 0.5);
  EXPECT_DOUBLE_EQ(point_feature_rate(centre, 0.3, 0.0).depth_m, -0.3);
  const PointFeature right{0.5, 2.0};
  EXPECT_DOUBLE_EQ(point_feature_rate(right, 0.4, 0.0).x, 0.5 * 0.4 / 2.0);  // Expands outward.
  EXPECT_DOUBLE_EQ(point_feature_rate(right, 0.0, 1.0).x, 1.25);
  EXPECT_DOUBLE_EQ(point_feature_rate(right, 0.0, 1.0).depth_m, -1.0);
}

TEST(ImageJacobianTest, PureRotationMatchesTheClosedForm) {
  const double x0 = -0.3;
  const std::optional<PointFeature> f = propagate_point_feature({x0, 3.0}, 0.0, 0.7, 0.5);
  ASSERT_TRUE(f.has_value());
  EXPECT_NEAR(f->x, std::tan(std::atan(x0) + 0.35), 1e-9);
  EXPECT_NEAR(f->depth_m * std::sqrt(1.0 + f->x * f->x), 3.0 * std::sqrt(1.0 + x0 * x0), 1e-9);
}

TEST(ImageJacobianTest, IntegrationMatchesExactReprojectionAlongRollouts) {
  const CameraModel camera(CameraOptions{});
  const Pose2 start{1.0, -2.0, 0.4};
  const std::vector<std::vector<Eigen::Vector2d>> plans = {
      std::vector<Eigen::Vector2d>(20, {0.5, 0.0}),
      std::vector<Eigen::Vector2d>(20, {0.0, -1.2}),
      std::vector<Eigen::Vector2d>(20, {0.3, 0.8}),
      {{0.5, 1.5}, {0.5, 1.0}, {0.2, -0.5}, {0.0, -1.5}, {0.4, 0.0}, {0.1, 0.3}, {0.5, -0.2}}};
  for (const double u0 : {40.0, 320.0, 600.0}) {
    for (const auto& plan : plans) {
      const Trajectory t = rollout(start, plan, 0.1);
      const PointFeature seen = feature_of_observation(u0, 3.0, camera);
      const Eigen::Vector2d point = back_project(start, seen);
      const auto predicted = predict_point_features(t, seen);
      const std::vector<double> c_x = predict_bbox_centres(t, u0, 3.0, camera);
      ASSERT_EQ(predicted.size(), t.size());
      for (std::size_t k = 0; k < t.size(); ++k) {
        const PointFeature exact = project_point(t[k].pose, point);
        if (exact.depth_m <= 0.0 || std::abs(exact.x) > std::tan(deg_to_rad(80.0))) {
          EXPECT_FALSE(predicted[k].has_value()) << "u0 " << u0 << " sample " << k;
          break;  // Lost for good; the rest is checked by the lost-feature test.
        }
        ASSERT_TRUE(predicted[k].has_value()) << "u0 " << u0 << " sample " << k;
        EXPECT_NEAR(predicted[k]->x, exact.x, 1e-6 * (1.0 + exact.x * exact.x)) << k;
        EXPECT_NEAR(predicted[k]->depth_m, exact.depth_m, 1e-6);
        // And in pixels, through the camera model's own bearing convention.
        const double bearing = std::atan2((t[k].pose.inverse().transform_point(point)).y(),
                                          (t[k].pose.inverse().transform_point(point)).x());
        const std::optional<double> u = camera.column_of_bearing(bearing);
        if (u && *u > 0.0 && *u < 640.0) {
          EXPECT_NEAR(320.0 + 320.0 * c_x[k], *u, 1e-5);
        }
      }
    }
  }
}

TEST(ImageJacobianTest, EulerRolloutsAgreeForSmallSteps) {
  // A planner that integrates poses with forward Euler sees the same image motion to O(h).
  const PointFeature seen{0.4, 2.5};
  const Pose2 start{0.0, 0.0, 0.0};
  const Eigen::Vector2d point = back_project(start, seen);
  Trajectory t;
  TrajectorySample s;
  s.pose = start;
  for (int k = 0; k <= 200; ++k) {
    s.v_mps = 0.4;
    s.w_radps = -0.6;
    t.push_back(s);
    s.pose = {s.pose.x + 0.4 * 0.01 * std::cos(s.pose.theta),
              s.pose.y + 0.4 * 0.01 * std::sin(s.pose.theta), s.pose.theta - 0.6 * 0.01};
    s.t_s += 0.01;
  }
  const auto predicted = predict_point_features(t, seen);
  for (std::size_t k = 0; k < t.size(); ++k) {
    ASSERT_TRUE(predicted[k].has_value());
    EXPECT_NEAR(predicted[k]->x, project_point(t[k].pose, point).x, 5e-3) << k;
  }
}

TEST(ImageJacobianTest, DrivingThroughThePointLosesItAndSaturatesTheError) {
  const CameraModel camera(CameraOptions{});
  const Trajectory t = rollout({0, 0, 0}, std::vector<Eigen::Vector2d>(30, {0.5, 0.0}), 0.1);
  const double u0 = 330.0;  // Slightly right of centre, 1 m ahead.
  const auto predicted = predict_point_features(t, feature_of_observation(u0, 1.0, camera));
  EXPECT_TRUE(predicted[10].has_value());
  EXPECT_FALSE(predicted[25].has_value());
  EXPECT_FALSE(predicted.back().has_value());
  const std::vector<double> c_x = predict_bbox_centres(t, u0, 1.0, camera);
  EXPECT_GT(c_x[1], c_x[0]);  // Approaching pushes it outwards.
  EXPECT_DOUBLE_EQ(c_x.back(), 1.0);
}

TEST(ImageJacobianTest, ProjectionRoundTripsAndObservationsAreChecked) {
  const CameraModel camera(CameraOptions{});
  const Pose2 pose{2.0, 1.0, -2.0};
  const PointFeature f = feature_of_observation(100.0, 2.0, camera);
  EXPECT_NEAR(f.depth_m * std::sqrt(1.0 + f.x * f.x), 2.0, 1e-12);
  EXPECT_NEAR(f.x * camera.focal_px() + 320.0, 100.0, 1e-9);
  const PointFeature g = project_point(pose, back_project(pose, f));
  EXPECT_NEAR(g.x, f.x, 1e-12);
  EXPECT_NEAR(g.depth_m, f.depth_m, 1e-12);
  EXPECT_THROW(feature_of_observation(100.0, 0.0, camera), std::invalid_argument);
  EXPECT_THROW(feature_of_observation(NAN, 1.0, camera), std::invalid_argument);
  EXPECT_LT(project_point({0, 0, 0}, {-1.0, 0.5}).depth_m, 0.0);  // Behind the camera.
  EXPECT_TRUE(predict_point_features({}, f).empty());
}

}  // namespace
}  // namespace vlpg
