#include "server/service/exploration_run.h"

#include <cmath>
#include <utility>

#include "server/api/exploration_json.h"
#include "server/api/pose_json.h"

namespace vlpg::server {
namespace {

using nlohmann::json;

json service_event(MissionState state, double stamp_s, const std::string& message) {
  return {{"state", to_string(state)}, {"stamp", stamp_s}, {"message", message}};
}

json points_json(const std::vector<Pose2>& poses) {
  json out = json::array();
  for (const Pose2& p : poses) out.push_back({{"x", p.x}, {"y", p.y}});
  return out;
}

json frontiers_json(const std::vector<Frontier>& frontiers, double cell_area_m2) {
  json out = json::array();
  for (const Frontier& f : frontiers) {
    out.push_back({{"x", f.centroid.x()},
                   {"y", f.centroid.y()},
                   {"cells", f.cells.size()},
                   {"length_m", std::sqrt(cell_area_m2) * static_cast<double>(f.cells.size())},
                   {"reachable", f.goal.has_value()}});
  }
  return out;
}

}  // namespace

ExplorationOptions ExplorationRun::bounded(ExplorationOptions options,
                                           const ExplorationBounds& bounds) {
  if (bounds.max_robot_time_s) options.max_robot_time_s = *bounds.max_robot_time_s;
  return options;
}

ExplorationRun::ExplorationRun(std::int64_t id, const ExplorationBounds& bounds,
                               ExplorationOptions options, ExplorationRunContext context)
    : id_(id), bounds_(bounds), context_(context), session_(context.driver->session()) {
  ExplorationCallbacks callbacks;
  if (context_.views != nullptr) {
    callbacks.on_frame = [views = context_.views](const CameraFrame& frame) {
      views->offer(frame, std::nullopt);  // No object: views are only added.
    };
  }
  // No FrameEmbedding: the ViewSink embeds with the graph's encoder.
  controller_ = std::make_unique<ExplorationController>(context.driver->robot(), FrameEmbedding{},
                                                        bounded(std::move(options), bounds),
                                                        std::move(callbacks));
}

void ExplorationRun::start() {
  started_ = true;
  inserted_before_ = context_.views != nullptr ? context_.views->stats().inserted : 0;
  const double now = context_.driver->robot().now_s();
  next_progress_s_ = now;
  context_.recorder->record(
      id_, "started", now,
      service_event(MissionState::kExecuting, now, "exploring with the robot's own map"),
      MissionTransition{MissionState::kExecuting, "", ""});
}

void ExplorationRun::tick() {
  if (ended_) return;
  if (!started_) start();
  controller_->tick();
  const double now = context_.driver->robot().now_s();
  if (!controller_->done() && now + 1e-9 >= next_progress_s_) {
    next_progress_s_ = now + context_.progress_period_s;
    const ExplorationProgress p = controller_->progress();
    if (bounds_.max_area_m2 && p.explored_m2 >= *bounds_.max_area_m2) {
      area_reached_ = true;
      controller_->cancel("the area bound of " + std::to_string(std::lround(*bounds_.max_area_m2)) +
                          " m^2 was reached");
    } else {
      publish_progress(to_string(MissionState::kExecuting));
    }
  }
  if (controller_->done()) finish();
}

void ExplorationRun::cancel(const std::string& reason) {
  if (ended_) return;
  if (!started_) start();
  controller_->cancel(reason);
  finish();
}

void ExplorationRun::abort(const std::string& reason) {
  if (ended_) return;
  if (!started_) start();
  abort_reason_ = reason;
  controller_->cancel(reason);
  finish();
}

std::int64_t ExplorationRun::nodes_added() const {
  if (context_.views == nullptr) return 0;
  return static_cast<std::int64_t>(context_.views->stats().inserted - inserted_before_);
}

void ExplorationRun::publish_progress(std::string_view state) {
  const json progress = exploration_progress_json(controller_->progress(), nodes_added());
  context_.recorder->progress(id_, progress);
  const json null;
  const std::optional<Pose2>& goal = controller_->goal();
  context_.hub->publish(
      http::StreamTopic::kExploration,
      {{"exploration_id", id_},
       {"state", state},
       {"stamp", context_.driver->robot().now_s()},
       {"progress", progress},
       {"frontiers",
        frontiers_json(controller_->frontiers(), context_.driver->robot().occupancy().cell_area())},
       {"goal", goal ? pose_json(*goal) : null},
       {"path", goal ? points_json(controller_->path()) : json::array()}});
}

json ExplorationRun::result_json(const char* stop) const {
  const ExplorationResult& r = controller_->result();
  json given_up = json::array();
  for (const CoverageGap& g : r.given_up) {
    given_up.push_back(
        {{"x", g.aim.x()}, {"y", g.aim.y()}, {"area_m2", g.area_m2}, {"reason", g.reason}});
  }
  return {{"stop", stop},
          {"reason", r.reason},
          {"given_up", given_up},
          {"nodes_added", nodes_added()},
          {"explored_m2", r.explored_m2},
          {"robot_time_s", r.robot_time_s},
          {"seen_fraction", r.seen_fraction},
          {"frontiers_left", r.frontiers_left},
          {"goals_reached", r.goals_reached},
          {"coverage_goals", r.coverage_goals}};
}

void ExplorationRun::finish() {
  ended_ = true;
  // What the ViewSink still holds is committed before the end reports the nodes added.
  if (context_.views != nullptr) context_.views->flush();
  const ExplorationResult& r = controller_->result();
  MissionState state = MissionState::kSucceeded;
  const char* stop = to_string(r.stop);
  if (abort_reason_) {
    state = MissionState::kAborted;
    stop = "aborted";
  } else if (area_reached_) {
    stop = "max_area";
  } else if (r.stop == ExplorationStop::kCanceled) {
    state = MissionState::kCanceled;
  }
  publish_progress(to_string(state));
  const json result = result_json(stop);
  json payload = service_event(state, context_.driver->robot().now_s(), r.reason);
  payload["result"] = result;
  const std::string reason = state == MissionState::kSucceeded ? "" : r.reason;
  context_.recorder->record(id_, to_string(state), context_.driver->robot().now_s(),
                            std::move(payload), MissionTransition{state, reason, result.dump()});
}

}  // namespace vlpg::server
