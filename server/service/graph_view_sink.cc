#include "server/service/graph_view_sink.h"

#include <exception>
#include <utility>
#include <vector>

namespace vlpg::server {

GraphViewSink::GraphViewSink(GraphService& graph, FrameEmbedding embed, http::JsonLog& log)
    : graph_(graph), embed_(std::move(embed)), log_(log) {}

void GraphViewSink::offer(const CameraFrame& frame,
                          const std::optional<MissionSight>& /*mission*/) {
  const std::lock_guard<std::mutex> lock(mutex_);
  ++stats_.offered;
  if (last_frame_ && *last_frame_ == frame.sequence) return;
  last_frame_ = frame.sequence;
  std::optional<std::vector<float>> embedding;
  try {
    embedding = embed_(frame);
  } catch (const std::exception& e) {  // E.g. a frame of a size the encoder cannot take.
    log_.warn("a camera frame could not be embedded", {{"error", e.what()}});
  }
  if (!embedding) {
    ++stats_.failed;
    return;
  }
  ++stats_.embedded;
  try {
    const InsertResult inserted =
        graph_.insert_node({frame.stamp_s, frame.camera_pose, *embedding}, previous_);
    if (!inserted.inserted()) return;
    ++stats_.inserted;
    previous_ = inserted.id;
  } catch (const std::exception& e) {  // A view is not worth an activity; log and go on.
    log_.warn("a view was not added to the graph", {{"error", e.what()}});
  }
}

void GraphViewSink::break_chain() {
  const std::lock_guard<std::mutex> lock(mutex_);
  previous_.reset();
  last_frame_.reset();
}

ViewSinkStats GraphViewSink::stats() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

}  // namespace vlpg::server
