#include "server/service/perception_wiring.h"

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace vlpg::server {

std::shared_ptr<DetectionWorker> make_detection_worker(const GraphService& graph,
                                                       const ServeOptions& options) {
  if (!graph.frame_detector() || options.robot == "sim") return nullptr;
  DetectionWorkerOptions worker;
  worker.rate_hz = options.detection_rate_hz;
  return std::make_shared<DetectionWorker>(graph.frame_detector(), worker);
}

void register_detection_metrics(http::MetricsRegistry& metrics,
                                std::shared_ptr<const DetectionWorker> worker) {
  const char* const help =
      "robot frames at the service's detector (detected; replaced by a newer frame first; "
      "skipped by detection_rate_hz; failed)";
  const auto counter = [&](const char* outcome, std::uint64_t DetectionWorkerStats::*field) {
    metrics.counter_callback(
        "vlpg_detections_total", help,
        [worker, field] { return static_cast<double>(worker->stats().*field); },
        {{"outcome", outcome}});
  };
  counter("detected", &DetectionWorkerStats::detected);
  counter("replaced", &DetectionWorkerStats::replaced);
  counter("rate_limited", &DetectionWorkerStats::rate_limited);
  counter("failed", &DetectionWorkerStats::failed);
  metrics.gauge_callback("vlpg_detection_rate_hz", "detections per wall second, smoothed",
                         [worker] { return worker->stats().rate_hz; });
  metrics.gauge_callback("vlpg_detection_seconds", "wall time of the last detect() call, s",
                         [worker] { return worker->stats().last_detect_s; });
  metrics.gauge_callback("vlpg_detection_latency_seconds",
                         "wall time from a frame's offer to its detection, last frame, s",
                         [worker] { return worker->stats().last_latency_s; });
}

void register_view_sink_metrics(http::MetricsRegistry& metrics,
                                std::shared_ptr<const ViewSink> sink) {
  const char* const help =
      "camera frames offered to the graph (offered; embedded; inserted as nodes, eq. 2; "
      "dropped for a newer one; failed to embed)";
  const auto counter = [&](const char* outcome, std::uint64_t ViewSinkStats::*field) {
    metrics.counter_callback("vlpg_view_frames_total", help,
                             [sink, field] { return static_cast<double>(sink->stats().*field); },
                             {{"outcome", outcome}});
  };
  counter("offered", &ViewSinkStats::offered);
  counter("embedded", &ViewSinkStats::embedded);
  counter("inserted", &ViewSinkStats::inserted);
  counter("dropped", &ViewSinkStats::dropped);
  counter("failed", &ViewSinkStats::failed);
}

}  // namespace vlpg::server
