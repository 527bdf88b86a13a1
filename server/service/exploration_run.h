#ifndef VLPG_SERVER_SERVICE_EXPLORATION_RUN_H_
#define VLPG_SERVER_SERVICE_EXPLORATION_RUN_H_

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "core/nav/exploration_controller.h"
#include "server/http/stream_hub.h"
#include "server/robot/robot_driver.h"
#include "server/service/exploration_bounds.h"
#include "server/service/exploration_recorder.h"
#include "server/service/view_sink.h"

namespace vlpg::server {

// What a run borrows from the service; all must outlive the run.
struct ExplorationRunContext {
  ExplorationRecorder* recorder = nullptr;
  robot::RobotDriver* driver = nullptr;
  ViewSink* views = nullptr;  // Where the node period's frames go; null: nowhere.
  http::StreamHub* hub = nullptr;
  double progress_period_s = 0.5;  // Progress is stored and streamed this often, robot time, s.
};

// The exploration the worker runs: an ExplorationController over the driver's robot whose
// frames go to the ViewSink (embedded with the graph's encoder, whatever it is), bounded by
// robot time and explored area. It records "started" when it first ticks and its end with the
// result; in between it stores and streams (topic "exploration") its progress, frontiers, goal
// and path at most every progress_period_s. The nodes it added stay whatever ends it.
class ExplorationRun {
 public:
  // Throws std::invalid_argument for bad 'options' (as ExplorationController).
  ExplorationRun(std::int64_t id, const ExplorationBounds& bounds, ExplorationOptions options,
                 ExplorationRunContext context);
  ExplorationRun(const ExplorationRun&) = delete;
  ExplorationRun& operator=(const ExplorationRun&) = delete;

  std::int64_t id() const { return id_; }
  // The robot connection the run started on.
  std::uint64_t session() const { return session_; }
  bool done() const { return ended_; }
  // One control cycle on a new robot state.
  void tick();
  // Ends it now, canceled (by request) or aborted (the robot or the service went away).
  void cancel(const std::string& reason);
  void abort(const std::string& reason);
  const std::optional<Pose2>& goal() const { return controller_->goal(); }

 private:
  static ExplorationOptions bounded(ExplorationOptions options, const ExplorationBounds& bounds);
  void start();
  void publish_progress(std::string_view state);
  void finish();
  std::int64_t nodes_added() const;
  nlohmann::json result_json(const char* stop) const;

  std::int64_t id_;
  ExplorationBounds bounds_;
  ExplorationRunContext context_;
  std::uint64_t session_;
  std::unique_ptr<ExplorationController> controller_;
  bool started_ = false;
  bool ended_ = false;
  bool area_reached_ = false;
  std::optional<std::string> abort_reason_;
  std::uint64_t inserted_before_ = 0;  // The ViewSink's count when the run started.
  double next_progress_s_ = 0.0;
};

}  // namespace vlpg::server

#endif  // VLPG_SERVER_SERVICE_EXPLORATION_RUN_H_
