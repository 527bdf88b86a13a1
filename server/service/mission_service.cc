#include "server/service/mission_service.h"

#include <chrono>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <utility>

#include "core/eval/ground_truth.h"
#include "core/eval/sae.h"
#include "core/nav/mission_controller.h"
#include "core/perception/keyphrase.h"
#include "core/sim/frame_renderer.h"
#include "server/api/mission_json.h"
#include "server/http/base64.h"
#include "server/robot/remote_robot_driver.h"
#include "server/robot/sim_robot_driver.h"

namespace vlpg::server {

struct MissionService::Active {
  std::int64_t id = 0;
  std::uint64_t session = 0;  // The robot connection it started on.
  std::string object;
  std::unique_ptr<MissionController> controller;
};

namespace {

bool is_terminal(std::string_view type) {
  return type == "succeeded" || type == "canceled" || type == "aborted";
}

// The payload of an event the service itself records (not the controller): stored and streamed
// alike, with the mission id added on the stream.
nlohmann::json service_event(std::string_view type, std::string_view state, double stamp_s,
                             const std::string& message) {
  return {{"type", type}, {"state", state}, {"stamp", stamp_s}, {"message", message}};
}

const MissionServiceOptions& validated(const MissionServiceOptions& options) {
  options.validate();
  return options;
}

}  // namespace

void MissionServiceOptions::validate() const {
  const auto fail = [](const std::string& field, double value, const char* rule) {
    throw std::invalid_argument("MissionServiceOptions." + field + " must be " + rule + ", got " +
                                std::to_string(value));
  };
  if (!(std::isfinite(sim_rate) && sim_rate > 0.0)) fail("sim_rate", sim_rate, "> 0");
  if (!(std::isfinite(frame_period_s) && frame_period_s > 0.0)) {
    fail("frame_period_s", frame_period_s, "> 0");
  }
  if (!(std::isfinite(node_period_s) && node_period_s >= 0.0)) {
    fail("node_period_s", node_period_s, ">= 0");
  }
  if (jpeg_quality < 1 || jpeg_quality > 100) fail("jpeg_quality", jpeg_quality, "in 1..100");
  if (!start.is_finite()) fail("start", start.x, "finite");
  mission.validate();
  robot.validate();
}

MissionService::MissionService(World world, Hooks hooks, std::shared_ptr<http::StreamHub> hub,
                               http::JsonLog& log, const MissionServiceOptions& options,
                               robot::RobotLink* remote)
    : world_(std::move(world)),
      hooks_(std::move(hooks)),
      hub_(std::move(hub)),
      log_(log),
      options_(validated(options)),
      encoder_(world_.objects, SimEncoderOptions{}),
      truth_camera_(world_, options.robot.camera) {
  if (remote) {
    driver_ = std::make_unique<robot::RemoteRobotDriver>(*remote, world_.map);
  } else {
    driver_ = std::make_unique<robot::SimRobotDriver>(world_, options.start, options.robot,
                                                      options.sim_rate, encoder_);
  }
  int aborted = 0;
  hooks_.with_store([&](MissionStore& store) {
    aborted = store.abort_unfinished("service restarted", 0.0,
                                     nlohmann::json{{"reason", "service restarted"}}.dump());
  });
  if (aborted > 0)
    log_.warn("missions left unfinished by the last run aborted", {{"count", aborted}});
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
  std::int64_t id = 0;
  const double stamp = sim_now_s_.load();
  nlohmann::json payload =
      service_event("accepted", "accepted", stamp, "mission accepted: view the " + object);
  payload["text"] = text;
  payload["object"] = object;
  std::int64_t seq = 0;
  // Published under the store's lock, so the stream carries events in seq order.
  hooks_.with_store([&](MissionStore& store) {
    id = store.create(hooks_.site, text, object, "accepted", stamp, payload.dump());
    seq = store.last_seq();
    payload["mission_id"] = id;
    hub_->publish(http::StreamTopic::kEvents, static_cast<std::uint64_t>(seq), payload);
  });
  queue_.emplace_back(id, object);
  wake_.notify_all();
  MissionTicket ticket;
  ticket.queue_position = queue_.size() - 1 + (running_ ? 1 : 0);
  hooks_.with_store([&](MissionStore& store) { ticket.row = *store.get(id); });
  return ticket;
}

std::optional<MissionRow> MissionService::cancel(std::int64_t id) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = queue_.begin(); it != queue_.end(); ++it) {
      if (it->first != id) continue;
      queue_.erase(it);
      const std::string reason = "canceled before it started";
      nlohmann::json payload = service_event("canceled", "canceled", sim_now_s_.load(), reason);
      payload["reason"] = reason;
      std::int64_t seq = 0;
      hooks_.with_store([&](MissionStore& store) {
        seq = store.append_event(id, payload["stamp"].get<double>(), "canceled", payload.dump(),
                                 "canceled", reason);
        payload["mission_id"] = id;
        hub_->publish(http::StreamTopic::kEvents, static_cast<std::uint64_t>(seq), payload);
      });
      return get(id);
    }
    if (running_ == id && !cancel_running_) {
      cancel_running_ = true;
      nlohmann::json payload = service_event("canceling", "canceling", sim_now_s_.load(),
                                             "canceling: the robot stops at the next cycle");
      std::int64_t seq = 0;
      hooks_.with_store([&](MissionStore& store) {
        seq = store.append_event(id, payload["stamp"].get<double>(), "canceling", payload.dump(),
                                 "canceling");
        payload["mission_id"] = id;
        hub_->publish(http::StreamTopic::kEvents, static_cast<std::uint64_t>(seq), payload);
      });
    }
  }
  return get(id);
}

std::optional<MissionRow> MissionService::get(std::int64_t id) {
  std::optional<MissionRow> row;
  hooks_.with_store([&](MissionStore& store) { row = store.get(id); });
  return row;
}

std::vector<MissionRow> MissionService::list(std::optional<std::string> state, int limit,
                                             std::int64_t before) {
  std::vector<MissionRow> rows;
  hooks_.with_store([&](MissionStore& store) {
    rows =
        store.list(state ? std::optional<std::string_view>(*state) : std::nullopt, limit, before);
  });
  return rows;
}

std::vector<MissionEventRow> MissionService::events_after(std::int64_t seq,
                                                          std::optional<std::int64_t> mission,
                                                          int limit) {
  std::vector<MissionEventRow> rows;
  hooks_.with_store([&](MissionStore& store) { rows = store.events_after(seq, mission, limit); });
  return rows;
}

std::optional<nlohmann::json> MissionService::probability_map(std::int64_t id) {
  std::optional<nlohmann::json> map;
  std::int64_t after = 0;
  while (true) {
    const std::vector<MissionEventRow> rows = events_after(after, id, 256);
    for (const MissionEventRow& row : rows) {
      if (row.payload.find("\"probability_map\"") == std::string::npos) continue;
      const nlohmann::json payload = nlohmann::json::parse(row.payload, nullptr, false);
      if (!payload.is_discarded() && payload.contains("probability_map")) {
        map = payload["probability_map"];
      }
    }
    if (rows.size() < 256) break;
    after = rows.back().seq;
  }
  return map;
}

std::map<std::string, int> MissionService::state_counts() {
  std::map<std::string, int> counts;
  for (const char* state :
       {"accepted", "executing", "canceling", "succeeded", "canceled", "aborted"}) {
    counts[state] = 0;
  }
  hooks_.with_store([&](MissionStore& store) {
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
  for (const auto& [id, object] : queue_) {
    hooks_.with_store([&](MissionStore& store) {
      store.append_event(id, sim_now_s_.load(), "aborted",
                         nlohmann::json{{"reason", reason}}.dump(), "aborted", reason);
    });
  }
  queue_.clear();
}

void MissionService::run() {
  while (true) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      if (stopping_) break;
      if (!active_ && !queue_.empty()) {
        const auto [id, object] = queue_.front();
        queue_.pop_front();
        running_ = id;
        cancel_running_ = false;
        lock.unlock();
        start_next(id, object);
      }
    }
    step_active();
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (stopping_) break;
    }
    fresh_ = driver_->cycle();
  }
  if (active_) {
    active_->controller->abort(stop_reason_);  // The sink records it as aborted.
  }
  active_.reset();
}

void MissionService::start_next(std::int64_t id, const std::string& object) {
  active_ = std::make_unique<Active>();
  active_->id = id;
  active_->session = driver_->session();
  active_->object = object;
  active_->controller = std::make_unique<MissionController>(
      MissionContext{nullptr, &world_.map, &encoder_}, driver_->robot(), object, options_.mission,
      [this, id](const MissionEvent& event) { record(id, event); });
  log_.info("mission started", {{"mission_id", id}, {"object", object}});
  if (const auto reason = driver_->unavailable_reason()) {
    active_->controller->abort(*reason);
    return;
  }
  active_->controller->start_with_clusters(hooks_.query(object).clusters);
}

void MissionService::step_active() {
  bool cancel = false;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    cancel = cancel_running_;
  }
  if (active_ && cancel) active_->controller->cancel("canceled by request");
  if (active_ && !active_->controller->done()) {
    const auto unavailable = driver_->unavailable_reason();
    if (unavailable || driver_->session() != active_->session) {
      active_->controller->abort("robot link lost: " +
                                 unavailable.value_or("the robot reconnected"));
    } else if (fresh_) {
      active_->controller->tick();
    }
  }
  if (active_ && active_->controller->done()) {
    log_.info("mission ended", {{"mission_id", active_->id},
                                {"state", to_string(active_->controller->state())},
                                {"reason", active_->controller->result().reason}});
    active_.reset();
    const std::lock_guard<std::mutex> lock(mutex_);
    running_.reset();
    cancel_running_ = false;
  }
  Robot& robot = driver_->robot();
  if (!active_) robot.stop();
  sim_now_s_.store(robot.now_s());
  if (!fresh_) return;
  publish_pose();
  const double now = robot.now_s();
  if (now + 1e-9 >= next_frame_s_) {
    next_frame_s_ = now + options_.frame_period_s;
    if (hub_->clients() > 0) publish_frame();
  }
  if (active_ && options_.node_period_s > 0.0 && hooks_.offer_node && now + 1e-9 >= next_node_s_) {
    next_node_s_ = now + options_.node_period_s;
    offer_view(now);
  }
}

void MissionService::offer_view(double now) {
  const std::optional<robot::GraphView> view = driver_->graph_view(++node_seed_);
  if (view) hooks_.offer_node({now, view->pose, view->embedding});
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
  data["mission_id"] = active_ ? nlohmann::json(active_->id) : nlohmann::json();
  if (active_ && active_->controller->goal())
    data["goal"] = pose_json(*active_->controller->goal());
  hub_->publish(http::StreamTopic::kPose, data);
}

void MissionService::publish_frame() {
  std::optional<cv::Mat> taken = driver_->take_frame();
  if (!taken) return;
  cv::Mat& frame = *taken;
  nlohmann::json data = {
      {"stamp", driver_->robot().now_s()}, {"width", frame.cols}, {"height", frame.rows}};
  data["object"] = active_ ? nlohmann::json(active_->object) : nlohmann::json();
  data["detection"] = nullptr;
  data["pixel_error_px"] = nullptr;
  if (active_ && active_->controller->last_detection()) {
    const Detection& d = *active_->controller->last_detection();
    draw_box(frame, d.u_min, d.v_min, d.u_max, d.v_max, d.label);
    data["detection"] = detection_json(d);
    data["pixel_error_px"] = std::abs(0.5 * (d.u_min + d.u_max + 1) - 0.5 * frame.cols);
  }
  std::vector<unsigned char> jpeg;
  cv::imencode(".jpg", frame, jpeg, {cv::IMWRITE_JPEG_QUALITY, options_.jpeg_quality});
  data["jpeg"] = http::base64_encode(
      std::string_view(reinterpret_cast<const char*>(jpeg.data()), jpeg.size()));
  hub_->publish(http::StreamTopic::kFrame, data);
}

nlohmann::json MissionService::result_json(const MissionResult& result) {
  // Ground truth only where it is known (simulation); a real robot's mission has no SAE.
  const std::optional<Pose2> truth_pose = driver_->true_pose();
  std::optional<GroundTruthScore> truth;
  if (truth_pose) truth = score_end_pose(world_, truth_camera_, *truth_pose, active_->object);
  const bool success = result.state == MissionState::kSucceeded && truth && truth->success;
  nlohmann::json viewpoints = nlohmann::json::array();
  for (const Pose2& v : result.viewpoints) viewpoints.push_back(pose_json(v));
  const nlohmann::json null;
  nlohmann::json j = {
      {"final_pose", pose_json(result.final_pose)},
      {"true_final_pose", truth_pose ? pose_json(*truth_pose) : null},
      {"failure", std::string(to_string(result.failure))},
      {"angular_error_deg", truth ? nlohmann::json(truth->angular_error_deg) : null},
      {"in_view", truth ? nlohmann::json(truth->success) : null},
      {"sae", truth ? nlohmann::json(sae_term(success, truth->angular_error_deg)) : null},
      {"replans", result.replans},
      {"clusters_tried", result.clusters_tried},
      {"duration_s", result.duration_s},
      {"viewpoints", viewpoints}};
  j["pixel_error_px"] = nullptr;
  if (result.detection) {
    const Detection& d = *result.detection;
    j["pixel_error_px"] =
        std::abs(0.5 * (d.u_min + d.u_max + 1) - 0.5 * options_.robot.camera.image_width);
  }
  return j;
}

void MissionService::record(std::int64_t mission, const MissionEvent& event) {
  if (event.type == "accepted") return;  // Stored when the mission was submitted.
  nlohmann::json payload = event_payload(event);
  std::optional<std::string> state;
  std::string reason;
  std::string result;
  if (is_terminal(event.type)) {
    state = event.type;
    reason = active_->controller->result().reason;
    result = result_json(active_->controller->result()).dump();
    payload["result"] = nlohmann::json::parse(result);
  } else if (event.type == "phase" && event.phase == MissionPhase::kQuery) {
    state = "executing";
  }
  std::int64_t seq = 0;
  const std::string text = payload.dump();
  payload["mission_id"] = mission;
  if (event.probability_map) {
    nlohmann::json map = payload["probability_map"];
    map["mission_id"] = mission;
    hub_->publish(http::StreamTopic::kMap, map);
    payload.erase("probability_map");  // Large; clients get it on the map topic or by REST.
  }
  hooks_.with_store([&](MissionStore& store) {  // Publish under the lock: seq order.
    seq = store.append_event(mission, event.stamp_s, event.type, text,
                             state ? std::optional<std::string_view>(*state) : std::nullopt, reason,
                             result);
    hub_->publish(http::StreamTopic::kEvents, static_cast<std::uint64_t>(seq), payload);
  });
}

}  // namespace vlpg::server
