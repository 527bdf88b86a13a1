#include "server/foxglove/foxglove_bridge.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "server/foxglove/foxglove_messages.h"
#include "server/foxglove/foxglove_session.h"

namespace vlpg::server::foxglove {
namespace {

using nlohmann::json;
using SteadyClock = std::chrono::steady_clock;

constexpr std::size_t kRememberedMissions = 64;  // Accepted missions whose object is kept.

bool has_work(const auto& inbox) {
  return inbox.pose || inbox.frame || inbox.probability_map || !inbox.events.empty() ||
         inbox.map_changed || inbox.graph_changed;
}

bool same_pose(const std::optional<Pose2>& a, const std::optional<Pose2>& b) {
  if (!a || !b) return !a && !b;
  return a->x == b->x && a->y == b->y && a->theta == b->theta;
}

std::optional<std::int64_t> mission_of(const json& event) {
  const auto it = event.find("mission_id");
  if (it == event.end() || !it->is_number_integer()) return std::nullopt;
  return it->get<std::int64_t>();
}

}  // namespace

void FoxgloveBridgeOptions::validate() const {
  if (event_queue_limit < 1) throw std::invalid_argument("event_queue_limit must be >= 1");
  if (trail_poses < 2) throw std::invalid_argument("trail_poses must be >= 2");
  if (!(trail_spacing_m > 0.0)) throw std::invalid_argument("trail_spacing_m must be > 0");
  if (trail_period.count() < 0) throw std::invalid_argument("trail_period must be >= 0");
  if (nodes_period.count() < 0) throw std::invalid_argument("nodes_period must be >= 0");
  if (!(viewpoint.range_m > 0.0)) throw std::invalid_argument("viewpoint.range_m must be > 0");
  if (!(viewpoint.hfov_rad > 0.0 && viewpoint.hfov_rad < 6.283185307179586)) {
    throw std::invalid_argument("viewpoint.hfov_rad must be in (0, 2 pi)");
  }
  if (viewpoint.rays < 2) throw std::invalid_argument("viewpoint.rays must be >= 2");
}

FoxgloveBridge::FoxgloveBridge(Hooks hooks, FoxgloveBridgeOptions options, http::JsonLog& log)
    : hooks_(std::move(hooks)),
      options_((options.validate(), options)),
      log_(log),
      session_id_(std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(
                                     std::chrono::system_clock::now().time_since_epoch())
                                     .count())) {
  inbox_.map_changed = true;  // The map and the nodes are there for the first subscriber.
  worker_ = std::thread([this] { run(); });
}

FoxgloveBridge::~FoxgloveBridge() {
  {
    const std::lock_guard lock(inbox_mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  worker_.join();
}

void FoxgloveBridge::on_publish(http::StreamTopic topic, std::optional<std::uint64_t> seq,
                                const json& data) {
  using http::StreamTopic;
  if (topic == StreamTopic::kFrame && clients_.load() == 0) return;  // Nobody to see it.
  {
    const std::lock_guard lock(inbox_mutex_);
    switch (topic) {
      case StreamTopic::kPose:
        inbox_.pose = data;
        break;
      case StreamTopic::kFrame:
        inbox_.frame = data;
        break;
      case StreamTopic::kMap:
        // A probability map carries its grid; "map" says the site's map was replaced.
        if (data.is_object() && data.value("kind", "") == "probability") {
          inbox_.probability_map = data;
        } else {
          inbox_.map_changed = true;
        }
        break;
      case StreamTopic::kEvents:
        inbox_.events.emplace_back(seq.value_or(0), data);
        if (inbox_.events.size() > options_.event_queue_limit) {
          inbox_.events.pop_front();
          ++inbox_.events_dropped;
        }
        break;
      case StreamTopic::kGraph:
        inbox_.graph_changed = true;
        break;
      case StreamTopic::kExploration:  // Not a Foxglove channel (yet): its events are.
        break;
    }
  }
  wake_.notify_one();
}

std::size_t FoxgloveBridge::clients() const { return clients_.load(); }

void FoxgloveBridge::close_all() {
  std::vector<std::weak_ptr<FoxgloveSession>> snapshot;
  {
    const std::lock_guard lock(sessions_mutex_);
    for (const auto& [raw, weak] : sessions_) snapshot.push_back(weak);
  }
  for (const auto& weak : snapshot) {
    if (const auto session = weak.lock()) session->close_going_away();
  }
}

void FoxgloveBridge::join(const std::shared_ptr<FoxgloveSession>& session) {
  const std::lock_guard lock(sessions_mutex_);
  sessions_[session.get()] = session;
  clients_.store(sessions_.size());
}

void FoxgloveBridge::leave(FoxgloveSession* session) {
  const std::lock_guard lock(sessions_mutex_);
  sessions_.erase(session);
  clients_.store(sessions_.size());
}

std::optional<ChannelMessage> FoxgloveBridge::latest(Channel channel) const {
  const std::lock_guard lock(sessions_mutex_);
  return latest_[static_cast<std::size_t>(channel)];
}

void FoxgloveBridge::run() {
  std::unique_lock lock(inbox_mutex_);
  while (!stopping_) {
    SteadyClock::time_point deadline = SteadyClock::now() + std::chrono::seconds(1);
    if (trail_dirty_) deadline = std::min(deadline, next_trail_);
    if (nodes_dirty_ && !nodes_rescored_) deadline = std::min(deadline, next_nodes_);
    wake_.wait_until(lock, deadline, [this] { return stopping_ || has_work(inbox_); });
    if (stopping_) break;
    Inbox work = std::exchange(inbox_, Inbox{});
    lock.unlock();
    try {
      process(work);
    } catch (const std::exception& e) {  // A hook failed; the next publish tries again.
      log_.error("foxglove bridge: a stream message was not translated", {{"error", e.what()}});
    }
    lock.lock();
  }
}

void FoxgloveBridge::process(Inbox& inbox) {
  if (inbox.map_changed && hooks_.map) {
    map_ = hooks_.map();
    if (map_) emit(Channel::kMap, now_s_, occupancy_grid(*map_, now_s_));
  }
  if (inbox.events_dropped > 0) {  // Clients read what they missed by seq from REST.
    log_.warn("foxglove bridge: mission events were not translated in time",
              {{"dropped", inbox.events_dropped}});
  }
  if (inbox.pose) on_pose(*inbox.pose);
  for (const auto& [seq, event] : inbox.events) on_event(seq, event);
  if (inbox.probability_map) {
    emit(Channel::kProbabilityMap, now_s_, probability_grid(*inbox.probability_map, now_s_));
  }
  if (inbox.frame) {
    const double stamp = inbox.frame->value("stamp", now_s_);
    emit(Channel::kImage, stamp, compressed_image(*inbox.frame));
    emit(Channel::kAnnotations, stamp, image_annotations(*inbox.frame));
  }
  if (inbox.graph_changed) nodes_dirty_ = true;
  const SteadyClock::time_point now = SteadyClock::now();
  if (trail_dirty_ && now >= next_trail_) {
    const std::vector<Pose2> poses(trail_.begin(), trail_.end());
    emit(Channel::kTrail, now_s_, poses_in_frame(poses, now_s_));
    trail_dirty_ = false;
    next_trail_ = now + options_.trail_period;
  }
  if (nodes_dirty_ && (nodes_rescored_ || now >= next_nodes_) && hooks_.nodes) {
    const std::vector<Node> nodes = hooks_.nodes();
    emit(Channel::kNodes, now_s_, nodes_scene(nodes, scores_, scored_object_, now_s_));
    nodes_dirty_ = false;
    nodes_rescored_ = false;
    next_nodes_ = now + options_.nodes_period;
  }
}

void FoxgloveBridge::on_pose(const json& pose) {
  const std::optional<Pose2> p = parse_pose(pose);
  if (!p) return;
  now_s_ = pose.value("stamp", now_s_);
  emit(Channel::kPose, now_s_, pose_in_frame(*p, now_s_));
  emit(Channel::kTransform, now_s_, frame_transform(*p, now_s_));
  if (trail_.empty() ||
      std::hypot(p->x - trail_.back().x, p->y - trail_.back().y) >= options_.trail_spacing_m) {
    trail_.push_back(*p);
    if (trail_.size() > options_.trail_poses) trail_.pop_front();
    trail_dirty_ = true;
  }
  const auto goal = pose.find("goal");
  const std::optional<Pose2> g = goal == pose.end() ? std::nullopt : parse_pose(*goal);
  if (!same_pose(g, goal_) || !latest(Channel::kViewpoint)) {
    goal_ = g;
    emit(Channel::kViewpoint, now_s_,
         viewpoint_scene(goal_, map_.get(), options_.viewpoint, now_s_));
  }
}

void FoxgloveBridge::on_event(std::uint64_t seq, const json& event) {
  const double stamp = event.value("stamp", now_s_);
  emit(Channel::kEvents, stamp, mission_event(seq, event));
  emit(Channel::kLog, stamp, mission_log(event));
  const std::optional<std::int64_t> mission = mission_of(event);
  if (!mission) return;
  const std::string type = event.value("type", "");
  if (type == "accepted") {
    if (objects_.size() >= kRememberedMissions) objects_.clear();  // Only queued ones matter.
    objects_[*mission] = event.value("object", "");
    return;
  }
  const auto object = objects_.find(*mission);
  if (mission == scored_mission_ || object == objects_.end() || !hooks_.scores) return;
  // The mission started: colour the nodes by its query (the graph scores them again, as the
  // mission did when it started).
  scored_mission_ = mission;
  scored_object_ = object->second;
  nodes_dirty_ = true;
  nodes_rescored_ = true;
  try {
    scores_ = hooks_.scores(scored_object_);
  } catch (const std::exception& e) {  // Then the nodes are drawn unscored.
    scores_.clear();
    log_.warn("foxglove bridge: the nodes were not scored",
              {{"object", scored_object_}, {"error", e.what()}});
  }
}

void FoxgloveBridge::emit(Channel channel, double stamp_s, const json& message) {
  ChannelMessage m{channel, timestamp_ns(stamp_s),
                   std::make_shared<const std::string>(
                       message.dump(-1, ' ', false, json::error_handler_t::replace))};
  std::vector<std::weak_ptr<FoxgloveSession>> snapshot;
  {
    const std::lock_guard lock(sessions_mutex_);
    if (is_latest_only(channel)) latest_[static_cast<std::size_t>(channel)] = m;
    snapshot.reserve(sessions_.size());
    for (const auto& [raw, weak] : sessions_) snapshot.push_back(weak);
  }
  for (const auto& weak : snapshot) {
    if (const auto session = weak.lock(); session && session->subscribed(channel)) {
      session->send(m);
    }
  }
}

}  // namespace vlpg::server::foxglove
