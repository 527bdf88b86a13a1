#include "server/service/mission_run.h"

#include <cmath>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "core/eval/sae.h"
#include "core/perception/detection.h"
#include "server/api/mission_json.h"
#include "server/http/base64.h"
#include "server/service/frame_publisher.h"

namespace vlpg::server {
namespace {

// One line that answers the request: what the camera shows at the end, or why it does not.
std::string summary(const MissionResult& result, const std::optional<GroundTruthScore>& truth,
                    const std::string& object) {
  if (result.state == MissionState::kSucceeded) {
    std::string line = "the " + object + " is in view";
    if (truth && !truth->success) line += " (the simulator's truth disagrees: it is not)";
    return line;
  }
  std::string line = result.reason;
  if (result.detection) line += "; the camera last saw a " + result.detection->label;
  return line;
}

}  // namespace

MissionRun::MissionRun(std::int64_t id, std::string object, const MissionOptions& options,
                       MissionRunContext context)
    : id_(id),
      object_(std::move(object)),
      context_(context),
      session_(context.driver->session()),
      // The service queries the live graph itself (start_with_clusters): no graph here, only
      // its views' poses for a search.
      controller_(std::make_unique<MissionController>(
          MissionContext{}, context.driver->robot(), object_, options,
          [this](const MissionEvent& event) { on_event(event); }, context.graph_views)) {}

void MissionRun::on_event(const MissionEvent& event) {
  nlohmann::json payload = event_payload(event);
  std::optional<MissionTransition> transition;
  if (event.result) {
    const std::optional<std::string> frame = final_frame(*event.result);
    if (frame) payload["frame"] = {{"jpeg", *frame}};
    const nlohmann::json result = result_json(*event.result, frame.has_value());
    payload["result"] = result;
    transition = MissionTransition{event.result->state, event.result->reason, result.dump()};
  } else if (event.kind == MissionEventKind::kPhase && event.phase == MissionPhase::kQuery) {
    transition = MissionTransition{MissionState::kExecuting, "", ""};
  }
  context_.recorder->record(id_, event.kind, event.stamp_s, std::move(payload), transition);
}

std::optional<std::string> MissionRun::final_frame(const MissionResult& result) const {
  std::optional<cv::Mat> frame = context_.driver->latest_frame();
  if (!frame) return std::nullopt;
  const std::vector<unsigned char> jpeg =
      boxed_jpeg(*frame, result.detection, context_.jpeg_quality);
  return http::base64_encode(
      std::string_view(reinterpret_cast<const char*>(jpeg.data()), jpeg.size()));
}

nlohmann::json MissionRun::result_json(const MissionResult& result, bool has_frame) const {
  const std::optional<Pose2> truth_pose = context_.driver->true_pose();
  std::optional<GroundTruthScore> truth;
  if (truth_pose && context_.truth) truth = context_.truth->score(*truth_pose, object_);
  const bool success = result.state == MissionState::kSucceeded && truth && truth->success;
  // An angle to an object that is not in view measures nothing (a failure would show 160 deg,
  // 180 deg for a word the world lacks): both stay null unless the truth has it in view.
  const bool viewed = truth && truth->success;
  nlohmann::json viewpoints = nlohmann::json::array();
  for (const Pose2& v : result.viewpoints) viewpoints.push_back(pose_json(v));
  const nlohmann::json null;
  nlohmann::json j = {
      {"final_pose", pose_json(result.final_pose)},
      {"true_final_pose", truth_pose ? pose_json(*truth_pose) : null},
      {"failure", std::string(to_string(result.failure))},
      {"angular_error_deg", viewed ? nlohmann::json(truth->angular_error_deg) : null},
      {"in_view", truth ? nlohmann::json(truth->success) : null},
      {"sae", viewed ? nlohmann::json(sae_term(success, truth->angular_error_deg)) : null},
      {"replans", result.replans},
      {"clusters_tried", result.clusters_tried},
      {"duration_s", result.duration_s},
      {"viewpoints", viewpoints}};
  j["pixel_error_px"] = nullptr;
  if (result.detection) {
    const Detection& d = *result.detection;
    j["pixel_error_px"] = pixel_error_px(d, context_.image_width);
  }
  j["seen"] = {{"object", object_},
               {"detected", result.detection.has_value()},
               {"in_view", j["in_view"]},
               {"detection", result.detection ? detection_json(*result.detection) : null},
               {"frame", has_frame ? nlohmann::json(mission_frame_path(id_)) : null}};
  j["summary"] = summary(result, truth, object_);
  return j;
}

}  // namespace vlpg::server
