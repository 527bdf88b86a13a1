#ifndef VLPG_SERVER_SERVICE_GRAPH_VIEW_SINK_H_
#define VLPG_SERVER_SERVICE_GRAPH_VIEW_SINK_H_

#include <cstdint>
#include <mutex>
#include <optional>

#include "core/graph/pose_graph.h"
#include "core/perception/frame_embedding.h"
#include "server/http/json_log.h"
#include "server/service/graph_service.h"
#include "server/service/view_sink.h"

namespace vlpg::server {

// The synchronous ViewSink: offer() embeds the frame on the caller's thread with 'embed' (the
// graph's encoder: GraphService::frame_embedding), offers the view to the graph (eq. 2's
// novelty rule is GraphService's) and links each kept view to the previous kept one by an
// odometry edge. A frame already offered (same sequence) is counted but not embedded again:
// a robot that sent no new frame adds nothing. Thread-safe; 'graph' and 'log' must outlive it.
class GraphViewSink final : public ViewSink {
 public:
  GraphViewSink(GraphService& graph, FrameEmbedding embed, http::JsonLog& log);

  // Adds views only (insert_node): graph upkeep is AsyncViewSink's; 'mission' is not read.
  void offer(const CameraFrame& frame, const std::optional<MissionSight>& mission) override;
  void flush() override {}  // Every offer() has finished when it returns.
  void break_chain() override;
  ViewSinkStats stats() const override;

 private:
  GraphService& graph_;
  FrameEmbedding embed_;
  http::JsonLog& log_;

  mutable std::mutex mutex_;  // Guards everything below and serializes offer().
  ViewSinkStats stats_;
  std::optional<NodeId> previous_;           // The last kept view of the current chain.
  std::optional<std::uint64_t> last_frame_;  // Sequence of the last frame offered.
};

}  // namespace vlpg::server

#endif  // VLPG_SERVER_SERVICE_GRAPH_VIEW_SINK_H_
