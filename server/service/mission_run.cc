#include "server/service/mission_run.h"

#include <cmath>
#include <optional>
#include <utility>

#include "core/eval/sae.h"
#include "core/perception/detection.h"
#include "server/api/mission_json.h"

namespace vlpg::server {

MissionRun::MissionRun(std::int64_t id, std::string object, const MissionOptions& options,
                       MissionRunContext context)
    : id_(id),
      object_(std::move(object)),
      context_(context),
      session_(context.driver->session()),
      // The service queries the live graph itself (start_with_clusters): no graph here.
      controller_(std::make_unique<MissionController>(
          MissionContext{}, context.driver->robot(), object_, options,
          [this](const MissionEvent& event) { on_event(event); })) {}

void MissionRun::on_event(const MissionEvent& event) {
  nlohmann::json payload = event_payload(event);
  std::optional<MissionTransition> transition;
  if (event.result) {
    const nlohmann::json result = result_json(*event.result);
    payload["result"] = result;
    transition = MissionTransition{event.result->state, event.result->reason, result.dump()};
  } else if (event.kind == MissionEventKind::kPhase && event.phase == MissionPhase::kQuery) {
    transition = MissionTransition{MissionState::kExecuting, "", ""};
  }
  context_.recorder->record(id_, event.kind, event.stamp_s, std::move(payload), transition);
}

nlohmann::json MissionRun::result_json(const MissionResult& result) const {
  const std::optional<Pose2> truth_pose = context_.driver->true_pose();
  std::optional<GroundTruthScore> truth;
  if (truth_pose && context_.truth) truth = context_.truth->score(*truth_pose, object_);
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
    j["pixel_error_px"] = pixel_error_px(d, context_.image_width);
  }
  return j;
}

}  // namespace vlpg::server
