#ifndef VLPG_SERVER_SERVICE_PERCEPTION_WIRING_H_
#define VLPG_SERVER_SERVICE_PERCEPTION_WIRING_H_

#include <cstdint>
#include <memory>

#include "server/http/metrics_registry.h"
#include "server/service/detection_worker.h"
#include "server/service/graph_service.h"
#include "server/service/serve_options.h"
#include "server/service/view_sink.h"

namespace vlpg::server {

// The detection worker of a service whose graph has a frame detector (perception=clip) and a
// robot that is not the in-process simulator (which detects in its own step); null otherwise.
std::shared_ptr<DetectionWorker> make_detection_worker(const GraphService& graph,
                                                       const ServeOptions& options);

// vlpg_detections_total{outcome=detected|replaced|rate_limited|failed},
// vlpg_detection_rate_hz, vlpg_detection_seconds (one detect() call) and
// vlpg_detection_latency_seconds (a frame's offer to its result), read from 'worker'.
void register_detection_metrics(http::MetricsRegistry& metrics,
                                std::shared_ptr<const DetectionWorker> worker);

// vlpg_view_frames_total{outcome=offered|embedded|inserted|dropped|failed}, read from 'sink'.
void register_view_sink_metrics(http::MetricsRegistry& metrics,
                                std::shared_ptr<const ViewSink> sink);

}  // namespace vlpg::server

#endif  // VLPG_SERVER_SERVICE_PERCEPTION_WIRING_H_
