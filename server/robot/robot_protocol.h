#ifndef VLPG_SERVER_ROBOT_ROBOT_PROTOCOL_H_
#define VLPG_SERVER_ROBOT_ROBOT_PROTOCOL_H_

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>

#include "core/geometry/pose2.h"
#include "core/map/occupancy_grid.h"
#include "core/nav/robot.h"
#include "core/perception/detection.h"
#include "core/planning/unicycle_command.h"
#include "core/planning/unicycle_state.h"

// The robot link (README "Robot link"): JSON text frames over a WebSocket at /api/v1/robot,
// one object per frame with an "op". Shapes borrow ROS 2's: stamps as builtin_interfaces/Time
// {sec, nanosec}, poses as geometry_msgs/Pose {position, orientation (a quaternion)},
// odometry as nav_msgs/Odometry, velocity commands as geometry_msgs/Twist, goals, feedback and
// results as nav2_msgs/action/NavigateToPose.
namespace vlpg::server::robot {

inline constexpr int kProtocolVersion = 1;
inline constexpr char kRobotLinkPath[] = "/api/v1/robot";

// A frame the link's protocol does not allow: the reply {"op": "error", "error": {"code":
// 'code', "message": what(), "field": 'field'}} says why ('field': the JSON path at fault,
// empty for the whole frame). Codes: malformed_json, invalid_type, missing_field,
// unknown_field, invalid_value, unknown_op.
class RobotProtocolError : public std::runtime_error {
 public:
  RobotProtocolError(std::string code, const std::string& message, std::string field = "");

  const std::string& code() const { return code_; }
  const std::string& field() const { return field_; }

 private:
  std::string code_;
  std::string field_;
};

// Robot -> service.
// {"op": "hello", "name", "protocol", "capabilities": ["cmd_vel", "goal_pose", "detections"]}
struct Hello {
  std::string name;
  int protocol = kProtocolVersion;
  RobotCapabilities capabilities;
  // "detections": the robot runs its own detector and sends "detection" reports for the phrase
  // the service asks for; without it the service detects in the robot's frames.
  bool detections = false;
};
struct Odometry {  // {"op": "odometry", "header", "pose", "twist", "ground_truth"?}
  double stamp_s = 0.0;
  UnicycleState state;
  std::optional<Pose2> ground_truth;  // Simulated robots only: the true pose, for scoring.
};
struct MapUpdate {  // {"op": "map", "header", "map": <GET /api/v1/map's JSON>}
  double stamp_s = 0.0;
  OccupancyGrid map;
};
struct DetectionReport {  // {"op": "detection", "header", "object", "camera_pose", "detection"}
  double stamp_s = 0.0;
  std::string object;
  Pose2 camera_pose;
  std::optional<Detection> detection;  // null: the object is not in this frame.
};
struct Frame {  // {"op": "frame", "header", "format": "jpeg", "data": base64, "camera_pose"?}
  double stamp_s = 0.0;
  std::string jpeg;  // The JPEG bytes.
  // The robot's estimate of the camera pose at capture, map frame; absent: the service takes
  // the pose of the odometry it holds when it reads the frame.
  std::optional<Pose2> camera_pose;
};
struct NavigationFeedback {  // {"op": "navigate_feedback" | "navigate_result", "goal_id", ...}
  std::uint64_t goal_id = 0;
  NavigationStatus status = NavigationStatus::kActive;
  double distance_remaining_m = 0.0;
};
using RobotMessage =
    std::variant<Hello, Odometry, MapUpdate, DetectionReport, Frame, NavigationFeedback>;

// Parses one robot -> service frame. Throws RobotProtocolError naming the field at fault.
RobotMessage parse_robot_message(std::string_view text);
nlohmann::json to_json(const RobotMessage& message);

// Service -> robot.
struct Welcome {  // {"op": "welcome", "session", "protocol", "control_period"}
  std::uint64_t session = 0;
  double control_period_s = 0.1;
};
struct VelocityCommand {  // {"op": "cmd_vel", "linear": {x, y, z}, "angular": {x, y, z}}
  UnicycleCommand command;
};
struct NavigateToPose {  // {"op": "navigate_to_pose", "goal_id", "pose": {header, pose}}
  std::uint64_t goal_id = 0;
  Pose2 goal;
};
struct CancelGoal {  // {"op": "cancel_goal", "goal_id"}
  std::uint64_t goal_id = 0;
};
struct Stop {};        // {"op": "stop"}: cancel any goal and hold zero velocity.
struct DetectTarget {  // {"op": "detect", "object": "stove" | null}
  std::optional<std::string> object;
};
struct LinkError {  // {"op": "error", "error": {"code", "message", "field"}}
  std::string code;
  std::string message;
  std::string field;
};
using ServiceMessage = std::variant<Welcome, VelocityCommand, NavigateToPose, CancelGoal, Stop,
                                    DetectTarget, LinkError>;

// Parses one service -> robot frame. Throws RobotProtocolError naming the field at fault.
ServiceMessage parse_service_message(std::string_view text);
nlohmann::json to_json(const ServiceMessage& message);

// builtin_interfaces/Time and geometry_msgs/Pose (planar: z = 0, yaw only).
nlohmann::json stamp_json(double stamp_s);
nlohmann::json ros_pose_json(const Pose2& pose);
// Throws RobotProtocolError naming 'path' (or a field under it).
Pose2 parse_ros_pose(const nlohmann::json& value, const std::string& path);

}  // namespace vlpg::server::robot

#endif  // VLPG_SERVER_ROBOT_ROBOT_PROTOCOL_H_
