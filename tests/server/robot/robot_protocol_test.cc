#include "server/robot/robot_protocol.h"

#include <gtest/gtest.h>

#include <cmath>

namespace vlpg::server::robot {
namespace {

using nlohmann::json;

template <typename T>
T round_trip_robot(const RobotMessage& m) {
  const RobotMessage back = parse_robot_message(to_json(m).dump());
  EXPECT_TRUE(std::holds_alternative<T>(back)) << to_json(m).dump();
  return std::get<T>(back);
}

template <typename T>
T round_trip_service(const ServiceMessage& m) {
  const ServiceMessage back = parse_service_message(to_json(m).dump());
  EXPECT_TRUE(std::holds_alternative<T>(back)) << to_json(m).dump();
  return std::get<T>(back);
}

std::string error_field(const std::string& text) {
  try {
    parse_robot_message(text);
  } catch (const RobotProtocolError& e) {  // The link's own error, not an HTTP status type.
    return e.code() + " " + e.field();
  }
  return "accepted";
}

TEST(RobotProtocolTest, EveryRobotMessageRoundTrips) {
  const Hello h = round_trip_robot<Hello>(Hello{"base-1", 1, {true, true}, false});
  EXPECT_EQ(h.name, "base-1");
  EXPECT_TRUE(h.capabilities.cmd_vel && h.capabilities.goal_pose);

  Odometry o{12.25, {{1.0, -2.0, 3.0}, 0.4, -0.2}, Pose2{1.1, -2.1, 2.9}};
  const Odometry o2 = round_trip_robot<Odometry>(o);
  EXPECT_NEAR(o2.stamp_s, 12.25, 1e-9);
  EXPECT_NEAR(o2.state.pose.x, 1.0, 1e-12);
  EXPECT_NEAR(o2.state.pose.theta, 3.0, 1e-12);  // Through the quaternion and back.
  EXPECT_NEAR(o2.state.v_mps, 0.4, 1e-12);
  EXPECT_NEAR(o2.state.w_radps, -0.2, 1e-12);
  ASSERT_TRUE(o2.ground_truth);
  EXPECT_NEAR(o2.ground_truth->theta, 2.9, 1e-12);

  const OccupancyGrid grid(3, 2, 0.05, {1.0, 2.0, 0.0}, {0, 100, -1, 0, 50, 0});
  const MapUpdate m = round_trip_robot<MapUpdate>(MapUpdate{1.0, grid});
  EXPECT_EQ(m.map.width(), 3);
  EXPECT_EQ(m.map.data(), grid.data());

  Detection d{10, 20, 30, 40, 0.75, "stove"};
  const DetectionReport r =
      round_trip_robot<DetectionReport>(DetectionReport{2.5, "stove", {1, 2, 0.5}, d});
  ASSERT_TRUE(r.detection);
  EXPECT_EQ(r.detection->u_max, 30);
  EXPECT_EQ(r.object, "stove");
  EXPECT_FALSE(
      round_trip_robot<DetectionReport>(DetectionReport{2.5, "tv", {}, std::nullopt}).detection);

  EXPECT_EQ(
      round_trip_robot<Frame>(Frame{3.0, std::string("\xff\xd8\xff\xe0 jpeg", 9), std::nullopt})
          .jpeg,
      std::string("\xff\xd8\xff\xe0 jpeg", 9));
  EXPECT_EQ(
      round_trip_robot<NavigationFeedback>(NavigationFeedback{7, NavigationStatus::kSucceeded, 0.0})
          .status,
      NavigationStatus::kSucceeded);
  EXPECT_NEAR(
      round_trip_robot<NavigationFeedback>(NavigationFeedback{7, NavigationStatus::kActive, 1.5})
          .distance_remaining_m,
      1.5, 1e-12);
}

TEST(RobotProtocolTest, EveryServiceMessageRoundTrips) {
  EXPECT_EQ(round_trip_service<Welcome>(Welcome{3, 0.1}).session, 3u);
  const VelocityCommand c = round_trip_service<VelocityCommand>(VelocityCommand{{0.3, -0.5}});
  EXPECT_DOUBLE_EQ(c.command.v_mps, 0.3);
  EXPECT_DOUBLE_EQ(c.command.w_radps, -0.5);
  const NavigateToPose n = round_trip_service<NavigateToPose>(NavigateToPose{4, {1, 2, -1.0}});
  EXPECT_EQ(n.goal_id, 4u);
  EXPECT_NEAR(n.goal.theta, -1.0, 1e-12);
  EXPECT_EQ(round_trip_service<CancelGoal>(CancelGoal{4}).goal_id, 4u);
  round_trip_service<Stop>(Stop{});
  EXPECT_EQ(round_trip_service<DetectTarget>(DetectTarget{"stove"}).object, "stove");
  EXPECT_FALSE(round_trip_service<DetectTarget>(DetectTarget{}).object);
  EXPECT_EQ(round_trip_service<LinkError>(LinkError{"invalid_type", "m", "pose.x"}).field,
            "pose.x");
}

TEST(RobotProtocolTest, StampsAreRosTime) {
  EXPECT_EQ(stamp_json(12.5), (json{{"sec", 12}, {"nanosec", 500000000}}));
  const json pose = ros_pose_json({0, 0, M_PI / 2});
  EXPECT_NEAR(pose["orientation"]["z"].get<double>(), std::sqrt(0.5), 1e-12);
}

TEST(RobotProtocolTest, BadMessagesNameTheField) {
  json o = to_json(RobotMessage{Odometry{1.0, {}, std::nullopt}});
  EXPECT_EQ(error_field("[1]"), "malformed_json ");
  EXPECT_EQ(error_field(json{{"name", "x"}}.dump()), "missing_field op");
  EXPECT_EQ(error_field(json{{"op", "fly"}}.dump()), "unknown_op op");
  json bad = o;
  bad["pose"]["position"].erase("y");
  EXPECT_EQ(error_field(bad.dump()), "missing_field pose.position.y");
  bad = o;
  bad["header"]["frame_id"] = "odom";
  EXPECT_EQ(error_field(bad.dump()), "invalid_value header.frame_id");
  bad = o;
  bad["extra"] = 1;
  EXPECT_EQ(error_field(bad.dump()), "unknown_field extra");
  bad = o;
  bad["pose"]["orientation"] = {{"x", 0}, {"y", 0}, {"z", 0}, {"w", 0}};
  EXPECT_EQ(error_field(bad.dump()), "invalid_value pose.orientation");
  json hello = to_json(RobotMessage{Hello{"r", 1, {}, false}});
  hello["capabilities"] = json::array({"fly"});
  EXPECT_EQ(error_field(hello.dump()), "invalid_value capabilities");
  hello["capabilities"] = json::array();
  EXPECT_EQ(error_field(hello.dump()), "invalid_value capabilities");
  hello["capabilities"] = json::array({"cmd_vel"});
  hello["protocol"] = 2;
  EXPECT_EQ(error_field(hello.dump()), "invalid_value protocol");
  json det = to_json(RobotMessage{DetectionReport{1, "stove", {}, Detection{5, 5, 4, 9, 0.5, ""}}});
  EXPECT_EQ(error_field(det.dump()), "invalid_value detection");
  det["detection"]["u_max"] = 6;
  det["detection"]["score"] = 1.5;
  EXPECT_EQ(error_field(det.dump()), "invalid_value detection.score");
  json frame = to_json(RobotMessage{Frame{1, "abcd", std::nullopt}});
  frame["format"] = "png";
  EXPECT_EQ(error_field(frame.dump()), "invalid_value format");
}

TEST(RobotProtocolTest, ImplausibleMapsAreRefusedAsOverHttp) {
  const OccupancyGrid grid(3, 2, 0.05, {1.0, 2.0, 0.0}, {0, 100, -1, 0, 50, 0});
  const json map = to_json(RobotMessage{MapUpdate{1.0, grid}});
  json bad = map;
  bad["map"]["resolution"] = 1e-300;
  EXPECT_EQ(error_field(bad.dump()), "invalid_map map.resolution");
  bad = map;
  bad["map"]["origin"]["x"] = 1e300;
  EXPECT_EQ(error_field(bad.dump()), "invalid_map map.origin.x");
  bad = map;
  bad["map"]["origin"]["theta"] = 1e10;
  EXPECT_EQ(error_field(bad.dump()), "invalid_map map.origin.theta");
}

TEST(RobotProtocolTest, EveryParserThrowsTheLinksOwnError) {
  // The shared JSON readers' errors come out as RobotProtocolError with their code and field.
  try {
    parse_service_message(json{{"op", 1}}.dump());
    ADD_FAILURE() << "accepted";
  } catch (const RobotProtocolError& e) {
    EXPECT_EQ(e.code(), "invalid_type");
    EXPECT_EQ(e.field(), "op");
  }
  EXPECT_THROW(parse_ros_pose(json::object(), "pose"), RobotProtocolError);
  EXPECT_THROW(parse_service_message("{\"op\": \"teleport\"}"), RobotProtocolError);
}

}  // namespace
}  // namespace vlpg::server::robot
