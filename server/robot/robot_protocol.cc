#include "server/robot/robot_protocol.h"

#include <cmath>
#include <string>
#include <utility>

#include "server/api/map_json.h"
#include "server/api/mission_json.h"
#include "server/http/api_error.h"
#include "server/http/base64.h"
#include "server/http/json_body.h"

namespace vlpg::server::robot {
namespace {

using nlohmann::json;

constexpr std::int64_t kMaxSeconds = std::int64_t{1} << 40;

Pose2 read_ros_pose(const json& value, const std::string& path);

std::string join(const std::string& path, const char* key) {
  return path.empty() ? std::string(key) : path + "." + key;
}

double number_at(const json& object, const char* key, const std::string& path) {
  return http::finite_number(http::required(object, key, path), join(path, key));
}

double parse_stamp(const json& header) {
  http::expect_object(header, "header", {"stamp", "frame_id"});
  const json& stamp = http::required(header, "stamp", "header");
  http::expect_object(stamp, "header.stamp", {"sec", "nanosec"});
  const std::int64_t sec = http::integer(http::required(stamp, "sec", "header.stamp"),
                                         "header.stamp.sec", 0, kMaxSeconds);
  const std::int64_t nanosec = http::integer(http::required(stamp, "nanosec", "header.stamp"),
                                             "header.stamp.nanosec", 0, 999'999'999);
  if (const json* frame = http::optional(header, "frame_id");
      frame && http::string_value(*frame, "header.frame_id") != "map") {
    throw RobotProtocolError("invalid_value", "poses are in the \"map\" frame", "header.frame_id");
  }
  return static_cast<double>(sec) + 1e-9 * static_cast<double>(nanosec);
}

double header_stamp(const json& body) { return parse_stamp(http::required(body, "header", "")); }

json header_json(double stamp_s) { return {{"stamp", stamp_json(stamp_s)}, {"frame_id", "map"}}; }

std::uint64_t goal_id(const json& body) {
  return static_cast<std::uint64_t>(
      http::integer(http::required(body, "goal_id", ""), "goal_id", 1, kMaxSeconds));
}

Detection parse_detection(const json& value) {
  http::expect_object(value, "detection", {"u_min", "v_min", "u_max", "v_max", "score", "label"});
  Detection d;
  const auto pixel = [&value](const char* key) {
    return static_cast<int>(
        http::integer(http::required(value, key, "detection"), join("detection", key), 0, 1 << 16));
  };
  d.u_min = pixel("u_min");
  d.v_min = pixel("v_min");
  d.u_max = pixel("u_max");
  d.v_max = pixel("v_max");
  if (d.u_max < d.u_min || d.v_max < d.v_min) {
    throw RobotProtocolError("invalid_value", "the box's max must not be below its min",
                             "detection");
  }
  d.score = number_at(value, "score", "detection");
  if (d.score < 0.0 || d.score > 1.0) {
    throw RobotProtocolError("invalid_value", "must be in [0, 1]", "detection.score");
  }
  if (const json* label = http::optional(value, "label")) {
    d.label = http::string_value(*label, "detection.label");
  }
  return d;
}

// Fills 'hello''s capabilities and its 'detections' flag.
void parse_capabilities(const json& value, Hello& hello) {
  if (!value.is_array() || value.empty()) {
    throw RobotProtocolError("invalid_value",
                             "a non-empty array of \"cmd_vel\", \"goal_pose\", \"detections\"",
                             "capabilities");
  }
  RobotCapabilities& caps = hello.capabilities;
  caps = {false, false};
  for (const json& c : value) {
    const std::string name = http::string_value(c, "capabilities[]");
    if (name == "cmd_vel") {
      caps.cmd_vel = true;
    } else if (name == "goal_pose") {
      caps.goal_pose = true;
    } else if (name == "detections") {
      hello.detections = true;
    } else {
      throw RobotProtocolError("invalid_value", "unknown capability \"" + name + "\"",
                               "capabilities");
    }
  }
}

Hello parse_hello(const json& body) {
  http::expect_object(body, "", {"op", "name", "protocol", "capabilities"});
  Hello h;
  h.name = http::string_value(http::required(body, "name", ""), "name");
  if (h.name.empty() || h.name.size() > 64) {
    throw RobotProtocolError("invalid_value", "1 to 64 characters", "name");
  }
  h.protocol = static_cast<int>(
      http::integer(http::required(body, "protocol", ""), "protocol", 1, kProtocolVersion));
  parse_capabilities(http::required(body, "capabilities", ""), h);
  return h;
}

Odometry parse_odometry(const json& body) {
  http::expect_object(body, "",
                      {"op", "header", "child_frame_id", "pose", "twist", "ground_truth"});
  Odometry o;
  o.stamp_s = header_stamp(body);
  o.state.pose = read_ros_pose(http::required(body, "pose", ""), "pose");
  const json& twist = http::required(body, "twist", "");
  http::expect_object(twist, "twist", {"linear", "angular"});
  const json& linear = http::required(twist, "linear", "twist");
  const json& angular = http::required(twist, "angular", "twist");
  http::expect_object(linear, "twist.linear", {"x", "y", "z"});
  http::expect_object(angular, "twist.angular", {"x", "y", "z"});
  o.state.v_mps = number_at(linear, "x", "twist.linear");
  o.state.w_radps = number_at(angular, "z", "twist.angular");
  if (const json* truth = http::optional(body, "ground_truth")) {
    o.ground_truth = read_ros_pose(*truth, "ground_truth");
  }
  return o;
}

DetectionReport parse_detection_report(const json& body) {
  http::expect_object(body, "", {"op", "header", "object", "camera_pose", "detection"});
  DetectionReport r;
  r.stamp_s = header_stamp(body);
  r.object = http::string_value(http::required(body, "object", ""), "object");
  r.camera_pose = read_ros_pose(http::required(body, "camera_pose", ""), "camera_pose");
  if (const json* d = http::optional(body, "detection")) r.detection = parse_detection(*d);
  return r;
}

Frame parse_frame(const json& body) {
  http::expect_object(body, "", {"op", "header", "format", "data", "camera_pose"});
  Frame f;
  f.stamp_s = header_stamp(body);
  if (const json* pose = http::optional(body, "camera_pose")) {
    f.camera_pose = read_ros_pose(*pose, "camera_pose");
  }
  if (http::string_value(http::required(body, "format", ""), "format") != "jpeg") {
    throw RobotProtocolError("invalid_value", "the only format is \"jpeg\"", "format");
  }
  auto bytes = http::base64_decode(http::string_value(http::required(body, "data", ""), "data"));
  if (!bytes || bytes->size() < 4) {
    throw RobotProtocolError("invalid_value", "data is not base64 of a JPEG", "data");
  }
  f.jpeg = std::move(*bytes);
  return f;
}

NavigationFeedback parse_navigation(const json& body, bool result) {
  NavigationFeedback n;
  if (result) {
    http::expect_object(body, "", {"op", "goal_id", "status"});
    n.goal_id = goal_id(body);
    const std::string status = http::string_value(http::required(body, "status", ""), "status");
    if (status == "succeeded") {
      n.status = NavigationStatus::kSucceeded;
    } else if (status == "aborted" || status == "canceled") {
      n.status = NavigationStatus::kFailed;
    } else {
      throw RobotProtocolError("invalid_value", "one of succeeded, aborted, canceled", "status");
    }
    return n;
  }
  http::expect_object(body, "", {"op", "goal_id", "distance_remaining"});
  n.goal_id = goal_id(body);
  n.distance_remaining_m = number_at(body, "distance_remaining", "");
  return n;
}

json parse_text(std::string_view text) {
  json body = json::parse(text, nullptr, false);
  if (body.is_discarded() || !body.is_object()) {
    throw RobotProtocolError("malformed_json", "each frame is one JSON object");
  }
  return body;
}

std::string op_of(const json& body) {
  return http::string_value(http::required(body, "op", ""), "op");
}

}  // namespace

json stamp_json(double stamp_s) {
  const double sec = std::floor(stamp_s);
  return {{"sec", static_cast<std::int64_t>(sec)},
          {"nanosec", std::min<std::int64_t>(999'999'999, std::llround((stamp_s - sec) * 1e9))}};
}

json ros_pose_json(const Pose2& pose) {
  return {{"position", {{"x", pose.x}, {"y", pose.y}, {"z", 0.0}}},
          {"orientation",
           {{"x", 0.0},
            {"y", 0.0},
            {"z", std::sin(0.5 * pose.theta)},
            {"w", std::cos(0.5 * pose.theta)}}}};
}

namespace {

Pose2 read_ros_pose(const json& value, const std::string& path) {
  http::expect_object(value, path, {"position", "orientation"});
  const json& p = http::required(value, "position", path);
  const json& q = http::required(value, "orientation", path);
  const std::string p_path = join(path, "position");
  const std::string q_path = join(path, "orientation");
  http::expect_object(p, p_path, {"x", "y", "z"});
  http::expect_object(q, q_path, {"x", "y", "z", "w"});
  const double qx = number_at(q, "x", q_path);
  const double qy = number_at(q, "y", q_path);
  const double qz = number_at(q, "z", q_path);
  const double qw = number_at(q, "w", q_path);
  const double norm = std::sqrt(qx * qx + qy * qy + qz * qz + qw * qw);
  if (std::abs(norm - 1.0) > 1e-3) {
    throw RobotProtocolError("invalid_value", "must be a unit quaternion", q_path);
  }
  // Yaw of the quaternion (planar robot: roll and pitch are ignored).
  const double yaw = std::atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz));
  return {number_at(p, "x", p_path), number_at(p, "y", p_path), yaw};
}

RobotMessage read_robot_message(std::string_view text) {
  const json body = parse_text(text);
  const std::string op = op_of(body);
  if (op == "hello") return parse_hello(body);
  if (op == "odometry") return parse_odometry(body);
  if (op == "map") {
    http::expect_object(body, "", {"op", "header", "map"});
    return MapUpdate{header_stamp(body), parse_map(http::required(body, "map", ""), "map")};
  }
  if (op == "detection") return parse_detection_report(body);
  if (op == "frame") return parse_frame(body);
  if (op == "navigate_feedback") return parse_navigation(body, false);
  if (op == "navigate_result") return parse_navigation(body, true);
  throw RobotProtocolError(
      "unknown_op",
      "unknown op \"" + op +
          "\"; a robot sends hello, odometry, map, detection, frame, navigate_feedback, "
          "navigate_result",
      "op");
}

struct RobotJson {
  json operator()(const Hello& h) const {
    json caps = json::array();
    if (h.capabilities.cmd_vel) caps.push_back("cmd_vel");
    if (h.capabilities.goal_pose) caps.push_back("goal_pose");
    if (h.detections) caps.push_back("detections");
    return {{"op", "hello"}, {"name", h.name}, {"protocol", h.protocol}, {"capabilities", caps}};
  }
  json operator()(const Odometry& o) const {
    json j = {{"op", "odometry"},
              {"header", header_json(o.stamp_s)},
              {"child_frame_id", "base_link"},
              {"pose", ros_pose_json(o.state.pose)},
              {"twist",
               {{"linear", {{"x", o.state.v_mps}, {"y", 0.0}, {"z", 0.0}}},
                {"angular", {{"x", 0.0}, {"y", 0.0}, {"z", o.state.w_radps}}}}}};
    if (o.ground_truth) j["ground_truth"] = ros_pose_json(*o.ground_truth);
    return j;
  }
  json operator()(const MapUpdate& m) const {
    return {{"op", "map"}, {"header", header_json(m.stamp_s)}, {"map", map_json(m.map)}};
  }
  json operator()(const DetectionReport& r) const {
    return {{"op", "detection"},
            {"header", header_json(r.stamp_s)},
            {"object", r.object},
            {"camera_pose", ros_pose_json(r.camera_pose)},
            {"detection", r.detection ? detection_json(*r.detection) : json()}};
  }
  json operator()(const Frame& f) const {
    json j = {{"op", "frame"},
              {"header", header_json(f.stamp_s)},
              {"format", "jpeg"},
              {"data", http::base64_encode(f.jpeg)}};
    if (f.camera_pose) j["camera_pose"] = ros_pose_json(*f.camera_pose);
    return j;
  }
  json operator()(const NavigationFeedback& n) const {
    if (n.status == NavigationStatus::kActive) {
      return {{"op", "navigate_feedback"},
              {"goal_id", n.goal_id},
              {"distance_remaining", n.distance_remaining_m}};
    }
    return {{"op", "navigate_result"},
            {"goal_id", n.goal_id},
            {"status", n.status == NavigationStatus::kSucceeded ? "succeeded" : "aborted"}};
  }
};

struct ServiceJson {
  json operator()(const Welcome& w) const {
    return {{"op", "welcome"},
            {"session", w.session},
            {"protocol", kProtocolVersion},
            {"control_period", w.control_period_s}};
  }
  json operator()(const VelocityCommand& c) const {
    return {{"op", "cmd_vel"},
            {"linear", {{"x", c.command.v_mps}, {"y", 0.0}, {"z", 0.0}}},
            {"angular", {{"x", 0.0}, {"y", 0.0}, {"z", c.command.w_radps}}}};
  }
  json operator()(const NavigateToPose& n) const {
    return {{"op", "navigate_to_pose"},
            {"goal_id", n.goal_id},
            {"pose", {{"header", header_json(0.0)}, {"pose", ros_pose_json(n.goal)}}}};
  }
  json operator()(const CancelGoal& c) const {
    return {{"op", "cancel_goal"}, {"goal_id", c.goal_id}};
  }
  json operator()(const Stop&) const { return {{"op", "stop"}}; }
  json operator()(const DetectTarget& t) const {
    return {{"op", "detect"}, {"object", t.object ? json(*t.object) : json()}};
  }
  json operator()(const LinkError& e) const {
    json error = {{"code", e.code}, {"message", e.message}};
    if (!e.field.empty()) error["field"] = e.field;
    return {{"op", "error"}, {"error", error}};
  }
};

ServiceMessage read_service_message(std::string_view text) {
  const json body = parse_text(text);
  const std::string op = op_of(body);
  if (op == "welcome") {
    return Welcome{static_cast<std::uint64_t>(http::integer(http::required(body, "session", ""),
                                                            "session", 0, kMaxSeconds)),
                   number_at(body, "control_period", "")};
  }
  if (op == "cmd_vel") {
    const json& linear = http::required(body, "linear", "");
    const json& angular = http::required(body, "angular", "");
    return VelocityCommand{{number_at(linear, "x", "linear"), number_at(angular, "z", "angular")}};
  }
  if (op == "navigate_to_pose") {
    const json& pose = http::required(body, "pose", "");
    return NavigateToPose{goal_id(body),
                          read_ros_pose(http::required(pose, "pose", "pose"), "pose.pose")};
  }
  if (op == "cancel_goal") return CancelGoal{goal_id(body)};
  if (op == "stop") return Stop{};
  if (op == "detect") {
    const json* object = http::optional(body, "object");
    return DetectTarget{object ? std::optional<std::string>(http::string_value(*object, "object"))
                               : std::nullopt};
  }
  if (op == "error") {
    const json& error = http::required(body, "error", "");
    const json* field = http::optional(error, "field");
    return LinkError{http::string_value(http::required(error, "code", "error"), "error.code"),
                     http::string_value(http::required(error, "message", "error"), "error.message"),
                     field ? http::string_value(*field, "error.field") : ""};
  }
  throw RobotProtocolError("unknown_op", "unknown op \"" + op + "\"", "op");
}

// Runs 'read', turning the shared JSON readers' http::ApiError (an HTTP status type) into
// the link's own error with the same code, message and field.
template <typename Read>
auto translated(Read read) -> decltype(read()) {
  try {
    return read();
  } catch (const http::ApiError& e) {
    throw RobotProtocolError(e.code(), e.what(), e.field());
  }
}

}  // namespace

RobotProtocolError::RobotProtocolError(std::string code, const std::string& message,
                                       std::string field)
    : std::runtime_error(message), code_(std::move(code)), field_(std::move(field)) {}

json to_json(const RobotMessage& message) { return std::visit(RobotJson{}, message); }
json to_json(const ServiceMessage& message) { return std::visit(ServiceJson{}, message); }

RobotMessage parse_robot_message(std::string_view text) {
  return translated([text] { return read_robot_message(text); });
}

ServiceMessage parse_service_message(std::string_view text) {
  return translated([text] { return read_service_message(text); });
}

Pose2 parse_ros_pose(const json& value, const std::string& path) {
  return translated([&] { return read_ros_pose(value, path); });
}

}  // namespace vlpg::server::robot
