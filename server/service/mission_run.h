#ifndef VLPG_SERVER_SERVICE_MISSION_RUN_H_
#define VLPG_SERVER_SERVICE_MISSION_RUN_H_

#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/nav/mission_controller.h"
#include "server/robot/robot_driver.h"
#include "server/service/ground_truth_scorer.h"
#include "server/service/mission_event_recorder.h"

namespace vlpg::server {

// What a run borrows from the service; all must outlive the run.
struct MissionRunContext {
  MissionEventRecorder* recorder = nullptr;
  robot::RobotDriver* driver = nullptr;
  const GroundTruthScorer* truth = nullptr;  // Null: no ground truth (results carry no SAE).
  int image_width = 640;                     // Of the robot's camera, for pixel errors, px.
  int jpeg_quality = 70;                     // Of the frame saved with the end event, 1..100.
  // The live graph's view poses, read when the mission searches for an object the graph does
  // not know; may be empty.
  std::function<std::vector<Pose2>()> graph_views;
};

// The mission the worker runs: its controller on the driver's robot and the controller's
// callback, which records each event with the state it moves the mission to (executing at the
// query phase, the end with its result, scored against the truth where there is one, and the
// camera frame it ended on, boxed, in the end event's "frame").
class MissionRun {
 public:
  // Throws std::invalid_argument for bad 'options' (as MissionController).
  MissionRun(std::int64_t id, std::string object, const MissionOptions& options,
             MissionRunContext context);
  MissionRun(const MissionRun&) = delete;
  MissionRun& operator=(const MissionRun&) = delete;

  std::int64_t id() const { return id_; }
  const std::string& object() const { return object_; }
  // The robot connection the run started on.
  std::uint64_t session() const { return session_; }
  MissionController& controller() { return *controller_; }
  const MissionController& controller() const { return *controller_; }

 private:
  void on_event(const MissionEvent& event);
  nlohmann::json result_json(const MissionResult& result, bool has_frame) const;
  // The frame the mission ends on as base64 JPEG, boxed; nullopt when the robot sent none.
  std::optional<std::string> final_frame(const MissionResult& result) const;

  std::int64_t id_;
  std::string object_;
  MissionRunContext context_;
  std::uint64_t session_;
  std::unique_ptr<MissionController> controller_;
};

}  // namespace vlpg::server

#endif  // VLPG_SERVER_SERVICE_MISSION_RUN_H_
