#include "server/robot/robot_link.h"

#include <type_traits>
#include <utility>

namespace vlpg::server::robot {

using SteadyClock = std::chrono::steady_clock;

std::optional<std::uint64_t> RobotLink::attach(std::shared_ptr<RobotConnection> connection,
                                               const Hello& hello) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (connection_) {
    ++counters_.rejected;
    return std::nullopt;
  }
  connection_ = std::move(connection);
  ++counters_.connections;
  // A new robot (or the same one back): what the last one said no longer holds, except the
  // counters waiters compare against.
  state_.session += 1;
  state_.name = hello.name;
  state_.capabilities = hello.capabilities;
  state_.sends_detections = hello.detections;
  state_.odometry.reset();
  state_.detection.reset();
  state_.navigation.reset();
  state_.frame.reset();
  changed_.notify_all();
  return state_.session;
}

void RobotLink::detach(const RobotConnection* connection) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (connection_.get() != connection) return;
  connection_.reset();
  changed_.notify_all();
}

namespace {

// Whether 'message' is stamped before the last message of its kind in 'state' (the session's).
bool is_stale(const RobotSnapshot& state, const RobotMessage& message) {
  if (const auto* o = std::get_if<Odometry>(&message)) {
    return state.odometry && o->stamp_s < state.odometry->stamp_s;
  }
  if (const auto* f = std::get_if<Frame>(&message)) {
    return state.frame && f->stamp_s < state.frame->stamp_s;
  }
  if (const auto* d = std::get_if<DetectionReport>(&message)) {
    return state.detection && d->stamp_s < state.detection->stamp_s;
  }
  return false;
}

}  // namespace

bool RobotLink::receive(const RobotConnection* connection, RobotMessage message) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (connection_.get() != connection) return true;
  if (is_stale(state_, message)) {
    ++counters_.stale_messages;
    return false;
  }
  ++counters_.messages_in;
  std::visit(
      [this](auto&& m) {
        using T = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<T, Odometry>) {
          state_.odometry = std::move(m);
          ++state_.odometry_count;
          last_odometry_wall_ = SteadyClock::now();
          changed_.notify_all();
        } else if constexpr (std::is_same_v<T, MapUpdate>) {
          state_.map = std::make_shared<const OccupancyGrid>(std::move(m.map));
          ++state_.map_version;
        } else if constexpr (std::is_same_v<T, DetectionReport>) {
          state_.detection = std::move(m);
        } else if constexpr (std::is_same_v<T, Frame>) {
          state_.frame = std::make_shared<const Frame>(std::move(m));
          ++state_.frame_count;
        } else if constexpr (std::is_same_v<T, NavigationFeedback>) {
          state_.navigation = m;
        }
        // A second hello changes nothing: the session refuses it before it gets here.
      },
      std::move(message));
  return true;
}

void RobotLink::count_invalid() {
  const std::lock_guard<std::mutex> lock(mutex_);
  ++counters_.invalid_messages;
}

void RobotLink::count_undecodable_frame() {
  const std::lock_guard<std::mutex> lock(mutex_);
  ++counters_.undecodable_frames;
}

RobotSnapshot RobotLink::snapshot() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  RobotSnapshot s = state_;
  if (!connection_) s.session = 0;
  return s;
}

RobotLinkStatus RobotLink::status() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  RobotLinkStatus s = counters_;
  s.connected = connection_ != nullptr;
  s.session = s.connected ? state_.session : 0;
  s.name = s.connected ? state_.name : "";
  s.capabilities = state_.capabilities;
  if (s.connected && state_.odometry) {
    s.odometry_age_s =
        std::chrono::duration<double>(SteadyClock::now() - last_odometry_wall_).count();
  }
  return s;
}

bool RobotLink::wait_for_odometry(std::uint64_t count, SteadyClock::time_point deadline) {
  std::unique_lock<std::mutex> lock(mutex_);
  const std::uint64_t session = state_.session;
  const bool connected = connection_ != nullptr;
  changed_.wait_until(lock, deadline, [&] {
    return interrupted_ || state_.odometry_count > count || (connected && !connection_) ||
           state_.session != session;
  });
  interrupted_ = false;
  return state_.odometry_count > count && connection_ != nullptr;
}

void RobotLink::interrupt() {
  const std::lock_guard<std::mutex> lock(mutex_);
  interrupted_ = true;
  changed_.notify_all();
}

void RobotLink::send(const ServiceMessage& message) {
  std::shared_ptr<RobotConnection> connection;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    connection = connection_;
    if (connection) ++counters_.messages_out;
  }
  if (connection) {
    connection->send(to_json(message).dump(), std::holds_alternative<VelocityCommand>(message));
  }
}

}  // namespace vlpg::server::robot
