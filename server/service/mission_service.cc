#include "server/service/mission_service.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <utility>

#include "core/options/option_checks.h"
#include "core/perception/keyphrase.h"
#include "server/api/exploration_json.h"
#include "server/api/mission_json.h"
#include "server/http/base64.h"

namespace vlpg::server {
namespace {

// The payload of an event the service itself records (not the controller).
nlohmann::json service_event(MissionState state, double stamp_s, const std::string& message) {
  return {{"state", to_string(state)}, {"stamp", stamp_s}, {"message", message}};
}

}  // namespace

MissionService::MissionService(std::unique_ptr<robot::RobotDriver> driver, Hooks hooks,
                               std::shared_ptr<http::StreamHub> hub, http::JsonLog& log,
                               const MissionServiceOptions& options,
                               std::unique_ptr<const GroundTruthScorer> truth)
    : hooks_(std::move(hooks)),
      hub_(std::move(hub)),
      log_(log),
      options_(vlpg::validated(options)),
      driver_(std::move(driver)),
      truth_(std::move(truth)),
      recorder_(hooks_.with_store, hub_),
      exploration_recorder_(hooks_.with_exploration_store, hub_),
      frames_(hub_, options_.frame_period_s, options_.jpeg_quality) {
  int aborted = 0;
  int explorations = 0;
  const std::string restarted = nlohmann::json{{"reason", "service restarted"}}.dump();
  recorder_.read([&](MissionStore& store) {  // Before any client: nothing to stream.
    aborted = store.abort_unfinished("service restarted", 0.0, restarted);
  });
  exploration_recorder_.read([&](ExplorationStore& store) {
    explorations = store.abort_unfinished("service restarted", 0.0, restarted);
  });
  if (aborted > 0)
    log_.warn("missions left unfinished by the last run aborted", {{"count", aborted}});
  if (explorations > 0) {
    log_.warn("explorations left unfinished by the last run aborted", {{"count", explorations}});
  }
  worker_ = std::thread([this] { run(); });
}

MissionService::~MissionService() { shutdown("service stopped"); }

MissionTicket MissionService::submit(const std::string& text) {
  const std::string object = extract_object_phrase(text);
  if (const auto reason = driver_->unavailable_reason()) throw RobotUnavailable(*reason);
  const std::lock_guard<std::mutex> lock(mutex_);
  if (stopping_) throw QueueFull("the service is shutting down");
  if (queue_.size() >= options_.queue_limit) {
    throw QueueFull(std::to_string(queue_.size()) + " missions are already queued (limit " +
                    std::to_string(options_.queue_limit) + ")");
  }
  const double stamp = sim_now_s_.load();
  nlohmann::json payload =
      service_event(MissionState::kAccepted, stamp, "mission accepted: view the " + object);
  payload["text"] = text;
  payload["object"] = object;
  const std::int64_t id = recorder_.accept(hooks_.site, text, object, stamp, std::move(payload));
  queue_.push_back({id, object, std::nullopt});
  wake_.notify_all();
  MissionTicket ticket;
  ticket.queue_position = queue_.size() - 1 + (running_ || running_exploration_ ? 1 : 0);
  ticket.row = *get(id);
  return ticket;
}

ExplorationTicket MissionService::explore(const ExplorationBounds& bounds, bool wait_for_robot) {
  if (!wait_for_robot) {
    if (const auto reason = driver_->unavailable_reason()) throw RobotUnavailable(*reason);
  }
  const std::lock_guard<std::mutex> lock(mutex_);
  if (stopping_) throw QueueFull("the service is shutting down");
  if (queue_.size() >= options_.queue_limit) {
    throw QueueFull(std::to_string(queue_.size()) + " activities are already queued (limit " +
                    std::to_string(options_.queue_limit) + ")");
  }
  const double stamp = sim_now_s_.load();
  nlohmann::json payload = service_event(MissionState::kAccepted, stamp, "exploration accepted");
  payload["bounds"] = bounds_json(bounds);
  const std::int64_t id =
      exploration_recorder_.accept(hooks_.site, bounds_json(bounds), stamp, std::move(payload));
  queue_.push_back({id, "", bounds});
  wake_.notify_all();
  ExplorationTicket ticket;
  ticket.queue_position = queue_.size() - 1 + (running_ || running_exploration_ ? 1 : 0);
  ticket.row = *get_exploration(id);
  return ticket;
}

std::optional<ExplorationRow> MissionService::cancel_exploration(std::int64_t id) {
  const std::lock_guard<std::mutex> lock(mutex_);
  for (auto it = queue_.begin(); it != queue_.end(); ++it) {
    if (it->id != id || !it->exploration) continue;
    queue_.erase(it);
    const std::string reason = "canceled before it started";
    nlohmann::json payload = service_event(MissionState::kCanceled, sim_now_s_.load(), reason);
    exploration_recorder_.record(id, to_string(MissionState::kCanceled), sim_now_s_.load(),
                                 std::move(payload),
                                 MissionTransition{MissionState::kCanceled, reason, ""});
    return get_exploration(id);
  }
  if (running_exploration_ == id && !cancel_running_) {
    cancel_running_ = true;
    const double stamp = sim_now_s_.load();
    exploration_recorder_.record(id, to_string(MissionState::kCanceling), stamp,
                                 service_event(MissionState::kCanceling, stamp,
                                               "canceling: the robot stops at the next cycle"),
                                 MissionTransition{MissionState::kCanceling, "", ""});
  }
  return get_exploration(id);
}

std::optional<ExplorationRow> MissionService::get_exploration(std::int64_t id) {
  std::optional<ExplorationRow> row;
  exploration_recorder_.read([&](ExplorationStore& store) { row = store.get(id); });
  return row;
}

std::vector<ExplorationRow> MissionService::list_explorations(std::optional<MissionState> state,
                                                              int limit, std::int64_t before) {
  std::vector<ExplorationRow> rows;
  exploration_recorder_.read(
      [&](ExplorationStore& store) { rows = store.list(state, limit, before); });
  return rows;
}

std::map<MissionState, int> MissionService::exploration_counts() {
  std::map<MissionState, int> counts;
  for (const MissionState state : kMissionStates) counts[state] = 0;
  exploration_recorder_.read([&](ExplorationStore& store) {
    for (const auto& [state, n] : store.count_by_state()) counts[state] = n;
  });
  return counts;
}

bool MissionService::exploring() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (running_exploration_) return true;
  for (const Activity& a : queue_) {
    if (a.exploration) return true;
  }
  return false;
}

std::optional<MissionRow> MissionService::cancel(std::int64_t id) {
  const std::lock_guard<std::mutex> lock(mutex_);
  for (auto it = queue_.begin(); it != queue_.end(); ++it) {
    if (it->id != id || it->exploration) continue;
    queue_.erase(it);
    const std::string reason = "canceled before it started";
    nlohmann::json payload = service_event(MissionState::kCanceled, sim_now_s_.load(), reason);
    payload["reason"] = reason;
    recorder_.record(id, MissionEventKind::kCanceled, sim_now_s_.load(), std::move(payload),
                     MissionTransition{MissionState::kCanceled, reason, ""});
    return get(id);
  }
  if (running_ == id && !cancel_running_) {
    cancel_running_ = true;
    const double stamp = sim_now_s_.load();
    recorder_.record(id, MissionEventKind::kCanceling, stamp,
                     service_event(MissionState::kCanceling, stamp,
                                   "canceling: the robot stops at the next cycle"),
                     MissionTransition{MissionState::kCanceling, "", ""});
  }
  return get(id);
}

std::optional<MissionRow> MissionService::get(std::int64_t id) {
  std::optional<MissionRow> row;
  recorder_.read([&](MissionStore& store) { row = store.get(id); });
  return row;
}

std::vector<MissionRow> MissionService::list(std::optional<MissionState> state, int limit,
                                             std::int64_t before) {
  std::vector<MissionRow> rows;
  recorder_.read([&](MissionStore& store) { rows = store.list(state, limit, before); });
  return rows;
}

std::vector<MissionEventRow> MissionService::events_after(std::int64_t seq,
                                                          std::optional<std::int64_t> mission,
                                                          int limit) {
  std::vector<MissionEventRow> rows;
  recorder_.read([&](MissionStore& store) { rows = store.events_after(seq, mission, limit); });
  return rows;
}

std::optional<std::string> MissionService::probability_map(std::int64_t id) {
  std::optional<std::string> map;
  recorder_.read([&](MissionStore& store) { map = store.latest_probability_map(id); });
  return map;
}

std::optional<std::string> MissionService::final_frame(std::int64_t id) {
  std::optional<std::string> jpeg;
  recorder_.read([&](MissionStore& store) { jpeg = store.final_frame_jpeg(id); });
  if (!jpeg) return std::nullopt;
  return http::base64_decode(*jpeg);
}

std::map<MissionState, int> MissionService::state_counts() {
  std::map<MissionState, int> counts;
  for (const MissionState state : kMissionStates) counts[state] = 0;
  recorder_.read([&](MissionStore& store) {
    for (const auto& [state, n] : store.count_by_state()) counts[state] = n;
  });
  return counts;
}

std::size_t MissionService::queued() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return queue_.size();
}

void MissionService::shutdown(const std::string& reason) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (stopping_ && !worker_.joinable()) return;
    stopping_ = true;
    stop_reason_ = reason;
  }
  wake_.notify_all();
  driver_->interrupt();
  if (worker_.joinable()) worker_.join();
  const std::lock_guard<std::mutex> lock(mutex_);
  for (const Activity& a : queue_) {
    const MissionTransition aborted{MissionState::kAborted, reason, ""};
    if (a.exploration) {
      exploration_recorder_.record(a.id, to_string(MissionState::kAborted), sim_now_s_.load(),
                                   {{"reason", reason}}, aborted);
    } else {
      recorder_.record(a.id, MissionEventKind::kAborted, sim_now_s_.load(), {{"reason", reason}},
                       aborted);
    }
  }
  queue_.clear();
}

void MissionService::run() {
  while (true) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      if (stopping_) break;
      // A queued mission waits while no robot can take it (e.g. one reconnected and has sent
      // no odometry yet) instead of starting only to be aborted.
      if (!active_ && !exploring_ && !queue_.empty() && !driver_->unavailable_reason()) {
        const Activity next = queue_.front();
        queue_.pop_front();
        (next.exploration ? running_exploration_ : running_) = next.id;
        cancel_running_ = false;
        lock.unlock();
        start_next(next);
      }
    }
    step_exploration();
    step_active();
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (stopping_) break;
    }
    fresh_ = driver_->cycle();
  }
  if (active_) active_->controller().abort(stop_reason_);  // Recorded as aborted.
  active_.reset();
  if (exploring_) exploring_->abort(stop_reason_);  // The nodes it added stay.
  exploring_.reset();
}

void MissionService::start_next(const Activity& activity) {
  // A simulated robot explores fast-forward (the dashboard still shows it live); missions run
  // at sim_rate. A real robot ignores this.
  driver_->set_time_scale(activity.exploration ? options_.exploration_sim_rate : options_.sim_rate);
  if (!activity.exploration) {
    start_mission(activity.id, activity.object);
    return;
  }
  const ExplorationRunContext context{&exploration_recorder_, driver_.get(), hooks_.views,
                                      hub_.get()};
  exploring_ = std::make_unique<ExplorationRun>(activity.id, *activity.exploration,
                                                options_.exploration, context);
  log_.info("exploration started", {{"exploration_id", activity.id}});
}

// Explorations tick here, missions in step_active(), which also ends the cycle for both.
void MissionService::step_exploration() {
  if (!exploring_) return;
  bool cancel = false;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    cancel = cancel_running_;
  }
  const auto unavailable = driver_->unavailable_reason();
  if (cancel) {
    exploring_->cancel("canceled by request");
  } else if (unavailable || driver_->session() != exploring_->session()) {
    exploring_->abort("robot link lost: " + unavailable.value_or("the robot reconnected"));
  } else if (fresh_) {
    if (driver_->session() != views_session_ && hooks_.views) {
      views_session_ = driver_->session();
      hooks_.views->break_chain();
    }
    exploring_->tick();
  }
  if (!exploring_->done()) return;
  const std::optional<ExplorationRow> row = get_exploration(exploring_->id());
  log_.info("exploration ended",
            {{"exploration_id", exploring_->id()},
             {"state", row ? std::string(to_string(row->state)) : std::string("?")},
             {"reason", row ? row->reason : ""}});
  exploring_.reset();
  driver_->set_time_scale(options_.sim_rate);
  const std::lock_guard<std::mutex> lock(mutex_);
  running_exploration_.reset();
  cancel_running_ = false;
}

void MissionService::start_mission(std::int64_t id, const std::string& object) {
  const MissionRunContext context{&recorder_,
                                  driver_.get(),
                                  truth_.get(),
                                  options_.robot.camera.image_width,
                                  options_.jpeg_quality,
                                  hooks_.graph_views};
  active_ = std::make_unique<MissionRun>(id, object, options_.mission, context);
  log_.info("mission started", {{"mission_id", id}, {"object", object}});
  if (const auto reason = driver_->unavailable_reason()) {
    active_->controller().abort(*reason);
    return;
  }
  active_->controller().start_with_clusters(hooks_.query(object, options_.mission.query).clusters);
}

void MissionService::step_active() {
  bool cancel = false;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    cancel = cancel_running_;
  }
  if (active_ && cancel) active_->controller().cancel("canceled by request");
  if (active_ && !active_->controller().done()) {
    const auto unavailable = driver_->unavailable_reason();
    if (unavailable || driver_->session() != active_->session()) {
      active_->controller().abort("robot link lost: " +
                                  unavailable.value_or("the robot reconnected"));
    } else if (fresh_) {
      active_->controller().tick();
    }
  }
  end_if_done();
  Robot& robot = driver_->robot();
  if (!active_ && !exploring_) robot.stop();
  sim_now_s_.store(robot.now_s());
  if (!fresh_) return;
  publish_pose();
  const double now = robot.now_s();
  frames_.on_cycle(*driver_, now, active_.get());
  if (active_ && options_.node_period_s > 0.0 && hooks_.views && now + 1e-9 >= next_node_s_) {
    next_node_s_ = now + options_.node_period_s;
    offer_view();
  }
}

void MissionService::end_if_done() {
  if (!active_ || !active_->controller().done()) return;
  const MissionResult& result = active_->controller().result();
  log_.info("mission ended", {{"mission_id", active_->id()},
                              {"state", to_string(result.state)},
                              {"reason", result.reason}});
  active_.reset();
  const std::lock_guard<std::mutex> lock(mutex_);
  running_.reset();
  cancel_running_ = false;
}

void MissionService::offer_view() {
  // Another connection's poses are in another odometry frame: no edge across it.
  if (driver_->session() != views_session_) {
    views_session_ = driver_->session();
    hooks_.views->break_chain();
  }
  const std::optional<CameraFrame> frame = driver_->robot().latest_frame();
  if (!frame) return;
  const MissionController& controller = active_->controller();
  hooks_.views->offer(*frame, MissionSight{active_->id(), controller.object_phrase(),
                                           controller.last_detection().has_value()});
}

void MissionService::publish_pose() {
  Robot& robot = driver_->robot();
  const UnicycleState s = robot.state();
  const std::optional<Pose2> truth = driver_->true_pose();
  nlohmann::json data = {{"stamp", robot.now_s()},
                         {"x", s.pose.x},
                         {"y", s.pose.y},
                         {"theta", s.pose.theta},
                         {"v", s.v_mps},
                         {"w", s.w_radps},
                         {"truth", truth ? pose_json(*truth) : nlohmann::json()}};
  data["mission_id"] = active_ ? nlohmann::json(active_->id()) : nlohmann::json();
  if (active_ && active_->controller().goal()) {
    data["goal"] = pose_json(*active_->controller().goal());
  }
  if (exploring_) {
    data["exploration_id"] = exploring_->id();
    if (exploring_->goal()) data["goal"] = pose_json(*exploring_->goal());
  }
  hub_->publish(http::StreamTopic::kPose, data);
}

}  // namespace vlpg::server
