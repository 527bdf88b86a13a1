#include "server/robot/ros2/ros2_link.h"

#include <algorithm>
#include <boost/asio/post.hpp>
#include <cmath>

#include "server/robot/ros2/ros2_codec.h"

namespace vlpg::server::robot::ros2 {

namespace net = boost::asio;
using SteadyClock = std::chrono::steady_clock;

namespace {

constexpr int kCmdVelSlot = 0;  // Latest-only slots of the connection: a newer command
constexpr int kGoalSlot = 1;    // replaces an unsent one.
constexpr std::uint64_t kLogEveryInvalid = 100;  // Log the 1st, 101st, ... refusal of a topic.

Time ros_time(double seconds) {
  Time t;
  const double whole = std::floor(seconds);
  t.sec = static_cast<std::int32_t>(whole);
  t.nanosec =
      static_cast<std::uint32_t>(std::min(999999999.0, std::round((seconds - whole) * 1e9)));
  return t;
}

bool accepts(const TopicStatus& input, const ServerChannel& c) {
  return c.encoding == "cdr" &&
         std::find(input.types.begin(), input.types.end(), c.schema_name) != input.types.end();
}

std::string joined(const std::vector<std::string>& types) {
  std::string out;
  for (const std::string& t : types) out += (out.empty() ? "" : " or ") + t;
  return out;
}

}  // namespace

Ros2Link::Ros2Link(Ros2Options options, http::JsonLog& log)
    : options_((options.validate(), std::move(options))),
      log_(log),
      work_(net::make_work_guard(io_)),
      client_(io_, options_.client, *this, log),
      grace_timer_(io_),
      state_(options_) {
  add_input("odometry", options_.odom_topic, {kOdometryType}, true);
  add_input("tf", options_.tf_topic, {kTfMessageType}, options_.map_frame != options_.odom_frame);
  add_input("tf_static", options_.tf_static_topic, {kTfMessageType}, false);
  add_input("map", options_.map_topic, {kOccupancyGridType}, true);
  add_input("camera", options_.camera_topic, {kCompressedImageType, kImageType}, true);
  if (!options_.camera_info_topic.empty()) {
    add_input("camera_info", options_.camera_info_topic, {kCameraInfoType}, false);
  }
  if (!options_.detections_topic.empty()) {
    add_input("detections", options_.detections_topic, {kStringType}, true);
  }
}

Ros2Link::~Ros2Link() {
  if (!thread_.joinable()) return;
  client_.stop();
  work_.reset();
  // The close handshake gets a moment; a bridge that does not answer does not hold shutdown.
  net::steady_timer deadline(io_, std::chrono::milliseconds(1500));
  deadline.async_wait([this](boost::system::error_code ec) {
    if (!ec) io_.stop();
  });
  net::post(io_, [this] { grace_timer_.cancel(); });
  thread_.join();
}

void Ros2Link::add_input(const std::string& role, const std::string& topic,
                         std::vector<std::string> types, bool required) {
  TopicStatus s;
  s.role = role;
  s.topic = topic;
  s.types = std::move(types);
  s.required = required;
  inputs_.push_back(std::move(s));
  channel_of_input_.push_back(0);
}

void Ros2Link::start() {
  client_.start();
  thread_ = std::thread([this] { io_.run(); });
}

void Ros2Link::on_connected(const ServerInfo& info) {
  std::uint64_t session = 0;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    server_ = info;
    connected_ = true;
    session = ++session_;
    grace_over_ = false;
    state_.reset(session);
    channels_.clear();
    client_advertised_.clear();
    for (std::size_t i = 0; i < inputs_.size(); ++i) {
      inputs_[i].state = "waiting";
      inputs_[i].advertised_type.clear();
      channel_of_input_[i] = 0;
    }
    changed_.notify_all();
  }
  log_.info("connected to the ROS 2 bridge", {{"url", options_.client.url},
                                              {"name", info.name},
                                              {"capabilities", info.capabilities},
                                              {"session", session}});
  if (!info.has("clientPublish")) {
    log_.warn("the bridge does not accept client messages: no commands can reach the robot",
              {{"url", options_.client.url}});
  }
  grace_timer_.expires_after(std::chrono::duration_cast<SteadyClock::duration>(
      std::chrono::duration<double>(options_.topic_grace_s)));
  grace_timer_.async_wait([this, session](boost::system::error_code ec) {
    if (!ec) report_missing(session);
  });
}

void Ros2Link::on_advertise(const Advertise& advertise) {
  const std::lock_guard<std::mutex> lock(mutex_);
  for (const ServerChannel& c : advertise.channels) {
    channels_[c.id] = c;
    for (std::size_t i = 0; i < inputs_.size(); ++i) {
      TopicStatus& input = inputs_[i];
      if (input.topic != c.topic || channel_of_input_[i] != 0) continue;
      input.advertised_type = c.schema_name;
      if (!accepts(input, c)) {
        input.state = "wrong_schema";
        log_.warn("refused a topic of the wrong type", {{"topic", c.topic},
                                                        {"advertised", c.schema_name},
                                                        {"encoding", c.encoding},
                                                        {"expected", joined(input.types)}});
        continue;
      }
      channel_of_input_[i] = c.id;
      input.state = "subscribed";
      // Subscription ids are the input's index + 1: one subscription per input.
      client_.send_text(subscribe_message(static_cast<std::uint32_t>(i + 1), c.id));
    }
  }
}

void Ros2Link::on_unadvertise(const Unadvertise& unadvertise) {
  const std::lock_guard<std::mutex> lock(mutex_);
  for (const std::uint32_t id : unadvertise.channel_ids) {
    channels_.erase(id);
    for (std::size_t i = 0; i < inputs_.size(); ++i) {
      if (channel_of_input_[i] != id) continue;
      channel_of_input_[i] = 0;
      inputs_[i].state = "missing";
      log_.warn("the bridge stopped advertising a topic", {{"topic", inputs_[i].topic}});
    }
  }
}

void Ros2Link::on_status(const ServerStatus& status) {
  const char* what = "bridge status";
  if (status.level >= 2) {
    log_.error(what, {{"message", status.message}});
  } else if (status.level == 1) {
    log_.warn(what, {{"message", status.message}});
  } else {
    log_.info(what, {{"message", status.message}});
  }
}

void Ros2Link::on_message(const MessageData& message) {
  const std::size_t input = message.subscription_id - 1;
  const std::lock_guard<std::mutex> lock(mutex_);
  if (message.subscription_id == 0 || input >= inputs_.size() || channel_of_input_[input] == 0) {
    return;  // A subscription this connection no longer has.
  }
  TopicStatus& status = inputs_[input];
  bytes_in_ += message.payload.size();
  status.bytes += message.payload.size();
  try {
    decode_into_state(input, message.payload);
    ++status.messages;
  } catch (const std::exception& e) {  // CdrError, Ros2MessageError, RobotProtocolError.
    if (status.invalid++ % kLogEveryInvalid == 0) {
      log_.warn("refused a message that does not decode as its type",
                {{"topic", status.topic},
                 {"type", status.advertised_type},
                 {"error", e.what()},
                 {"refused_so_far", status.invalid}});
    }
  }
}

void Ros2Link::decode_into_state(std::size_t input, std::string_view payload) {
  const std::string& role = inputs_[input].role;
  if (role == "odometry") {
    state_.on_odometry(decode_odometry(payload));
    last_odometry_wall_ = SteadyClock::now();
    changed_.notify_all();
  } else if (role == "tf" || role == "tf_static") {
    state_.on_tf(decode_tf_message(payload), role == "tf_static");
  } else if (role == "map") {
    state_.on_map(decode_occupancy_grid(payload));
  } else if (role == "camera") {
    if (inputs_[input].advertised_type == kImageType) {
      state_.on_image(decode_image(payload));
    } else {
      state_.on_compressed_image(decode_compressed_image(payload));
    }
  } else if (role == "camera_info") {
    state_.on_camera_info(decode_camera_info(payload));
  } else if (role == "detections") {
    state_.on_detection(decode_string(payload).data);
  }
}

void Ros2Link::on_disconnected(const std::string& why) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    connected_ = false;
    state_.disconnect();
    changed_.notify_all();
  }
  grace_timer_.cancel();
  log_.warn("lost the ROS 2 bridge; reconnecting", {{"url", options_.client.url}, {"why", why}});
}

void Ros2Link::report_missing(std::uint64_t session) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (session != session_ || !connected_) return;
  grace_over_ = true;
  for (TopicStatus& input : inputs_) {
    if (input.state != "waiting") continue;
    input.state = "missing";
    if (input.required) {
      log_.warn("the bridge does not advertise a topic",
                {{"topic", input.topic}, {"role", input.role}, {"types", joined(input.types)}});
    } else {
      log_.info("an optional topic is not advertised",
                {{"topic", input.topic}, {"role", input.role}});
    }
  }
}

Ros2Snapshot Ros2Link::snapshot() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return state_.snapshot();
}

bool Ros2Link::advertises(const std::string& topic) const {
  return std::any_of(channels_.begin(), channels_.end(),
                     [&topic](const auto& entry) { return entry.second.topic == topic; });
}

std::string Ros2Link::cmd_vel_type_locked() const {
  for (const auto& [id, c] : channels_) {
    if (c.topic == options_.cmd_vel_topic && c.schema_name == kTwistStampedType) {
      return kTwistStampedType;
    }
  }
  return kTwistType;
}

RobotCapabilities Ros2Link::capabilities_locked() const {
  bool goal = options_.control == Ros2Control::kGoalPose;
  if (options_.control == Ros2Control::kAuto) {
    goal = std::any_of(channels_.begin(), channels_.end(), [this](const auto& entry) {
      return entry.second.topic == options_.goal_topic &&
             entry.second.schema_name == kPoseStampedType;
    });
  }
  return {goal, !goal};
}

RobotCapabilities Ros2Link::capabilities() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return capabilities_locked();
}

Ros2LinkStatus Ros2Link::status() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  Ros2LinkStatus s;
  s.url = options_.client.url;
  s.connected = connected_;
  s.server_name = connected_ ? server_.name : "";
  s.session = connected_ ? session_ : 0;
  s.connections = session_;
  if (connected_ && state_.snapshot().odometry_stamp_s) {
    s.odometry_age_s =
        std::chrono::duration<double>(SteadyClock::now() - last_odometry_wall_).count();
  }
  s.capabilities = capabilities_locked();
  s.cmd_vel_type = cmd_vel_type_locked();
  s.topics = inputs_;
  s.messages_out = messages_out_;
  s.bytes_out = bytes_out_;
  s.bytes_in = bytes_in_;
  return s;
}

std::optional<std::string> Ros2Link::problem() const {
  const Ros2LinkStatus s = status();
  if (!s.connected) return "the ROS 2 bridge at " + s.url + " is not connected";
  for (const TopicStatus& t : s.topics) {
    if (!t.required) continue;
    if (t.state == "missing") {
      return "the bridge does not advertise " + t.topic + " (" + joined(t.types) + ")";
    }
    if (t.state == "wrong_schema") {
      return t.topic + " is " + t.advertised_type + ", expected " + joined(t.types);
    }
  }
  const Ros2Snapshot snap = snapshot();
  if (!snap.odometry_stamp_s) return "no odometry on " + options_.odom_topic + " yet";
  if (s.odometry_age_s > options_.odom_timeout_s) {
    return "no odometry on " + options_.odom_topic + " for " +
           std::to_string(s.odometry_age_s).substr(0, 4) + " s";
  }
  if (snap.pose_problem) return snap.pose_problem;
  return std::nullopt;
}

bool Ros2Link::wait_for_odometry(std::uint64_t count, SteadyClock::time_point deadline) {
  std::unique_lock<std::mutex> lock(mutex_);
  const std::uint64_t session = session_;
  const bool connected = connected_;
  changed_.wait_until(lock, deadline, [&] {
    return interrupted_ || state_.snapshot().odometry_count > count || (connected && !connected_) ||
           session_ != session;
  });
  interrupted_ = false;
  return state_.snapshot().odometry_count > count && connected_;
}

void Ros2Link::interrupt() {
  const std::lock_guard<std::mutex> lock(mutex_);
  interrupted_ = true;
  changed_.notify_all();
}

void Ros2Link::publish(Output output, const char* type, std::string payload) {
  net::post(io_, [this, output, type, payload = std::move(payload)]() mutable {
    const auto id = static_cast<std::uint32_t>(output);
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (!connected_ || !server_.has("clientPublish")) return;
      // Until the robot has said what its cmd_vel is (or topic_grace_s passed without a word),
      // a command could create the topic with the wrong type on the robot; and one encoded
      // before the advertise that changed the type is dropped, the next cycle sends another.
      if (output == Output::kCmdVel && (type != cmd_vel_type_locked() ||
                                        (!grace_over_ && !advertises(options_.cmd_vel_topic)))) {
        return;
      }
      // A channel carries one type: when the robot's advertise changed what cmd_vel is
      // (Twist before it arrived, TwistStamped after), the channel is advertised anew.
      const auto advertised = client_advertised_.find(id);
      if (advertised == client_advertised_.end() || advertised->second != type) {
        if (advertised != client_advertised_.end())
          client_.send_text(client_unadvertise_message(id));
        const std::string& topic = output == Output::kCmdVel ? options_.cmd_vel_topic
                                   : output == Output::kGoal ? options_.goal_topic
                                                             : options_.detection_target_topic;
        client_.send_text(client_advertise_message({id, topic, type}));
        client_advertised_[id] = type;
      }
      ++messages_out_;
      bytes_out_ += payload.size();
    }
    const int slot = output == Output::kCmdVel ? kCmdVelSlot
                     : output == Output::kGoal ? kGoalSlot
                                               : -1;
    client_.send_binary(client_message_data(id, payload), slot);
  });
}

void Ros2Link::publish_velocity(const UnicycleCommand& command) {
  Twist twist;
  twist.linear.x = command.v_mps;
  twist.angular.z = command.w_radps;
  std::string type;
  double stamp = 0.0;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    type = cmd_vel_type_locked();
    stamp = state_.snapshot().odometry_stamp_s.value_or(0.0);
  }
  if (type == kTwistStampedType) {
    publish(Output::kCmdVel, kTwistStampedType,
            encode(TwistStamped{{ros_time(stamp), options_.base_frame}, twist}));
  } else {
    publish(Output::kCmdVel, kTwistType, encode(twist));
  }
}

void Ros2Link::publish_goal(const Pose2& goal) {
  PoseStamped m;
  // Stamp zero: "the latest transform" to tf2, whatever clock (sim or wall) the robot runs.
  m.header.frame_id = options_.map_frame;
  m.pose.position = {goal.x, goal.y, 0.0};
  m.pose.orientation = {0.0, 0.0, std::sin(goal.theta / 2.0), std::cos(goal.theta / 2.0)};
  publish(Output::kGoal, kPoseStampedType, encode(m));
}

void Ros2Link::publish_detection_target(const std::string& object) {
  publish(Output::kDetectionTarget, kStringType, encode(String{object}));
}

}  // namespace vlpg::server::robot::ros2
