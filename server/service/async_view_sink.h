#ifndef VLPG_SERVER_SERVICE_ASYNC_VIEW_SINK_H_
#define VLPG_SERVER_SERVICE_ASYNC_VIEW_SINK_H_

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <thread>

#include "core/graph/pose_graph.h"
#include "core/perception/frame_embedding.h"
#include "server/http/json_log.h"
#include "server/service/graph_service.h"
#include "server/service/view_sink.h"

namespace vlpg::server {

struct AsyncViewSinkOptions {
  // Frames waiting for the encoder, >= 1. A frame offered to a full queue drops the oldest
  // waiting one (counted), so the newest frame is always kept and memory stays bounded.
  std::size_t queue_capacity = 4;

  // Throws std::invalid_argument naming the field when a value is out of range.
  void validate() const;
};

// The ViewSink whose encoder runs on a worker thread: offer() queues the frame and returns at
// once, the worker embeds it ('embedding': the image tower for CLIP, the privileged view for the
// simulator) and offers the view to the graph through GraphService::insert_view (eq. 2's
// novelty rule; during a mission, the nodes the view shows to be stale for its object retired),
// linking each kept view to the robot's previous one by an odometry edge. Thread-safe.
class AsyncViewSink final : public ViewSink {
 public:
  // 'graph' and 'log' must outlive this. Throws std::invalid_argument for bad 'options' or an
  // empty 'embedding'.
  AsyncViewSink(GraphService& graph, FrameEmbedding embedding, http::JsonLog& log,
                AsyncViewSinkOptions options = {});
  // Finishes the frame in the encoder; frames still waiting are dropped (and counted).
  ~AsyncViewSink() override;

  void offer(const CameraFrame& frame, const std::optional<MissionSight>& mission) override;
  void flush() override;
  void break_chain() override;
  ViewSinkStats stats() const override;

 private:
  struct Pending {
    CameraFrame frame;
    std::optional<MissionSight> mission;
    std::uint64_t chain = 0;  // The chain it was offered in (break_chain() starts a new one).
  };
  void run();
  void keep(const Pending& pending);  // Embeds and offers one frame, on the worker.

  GraphService& graph_;
  FrameEmbedding embedding_;
  http::JsonLog& log_;
  AsyncViewSinkOptions options_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;  // Worker: a frame or stop.
  std::condition_variable idle_;  // flush(): the queue ran empty.
  std::deque<Pending> queue_;
  bool busy_ = false;  // The worker holds a frame.
  bool stopping_ = false;
  std::uint64_t chain_ = 0;
  ViewSinkStats stats_;
  // Worker only: the last kept view and the chain it belongs to.
  std::optional<NodeId> previous_;
  std::uint64_t previous_chain_ = 0;
  std::thread thread_;  // Last: starts once everything above exists.
};

}  // namespace vlpg::server

#endif  // VLPG_SERVER_SERVICE_ASYNC_VIEW_SINK_H_
