#include "server/service/async_view_sink.h"

#include <exception>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace vlpg::server {

void AsyncViewSinkOptions::validate() const {
  if (queue_capacity < 1) {
    throw std::invalid_argument("AsyncViewSinkOptions.queue_capacity must be >= 1, got " +
                                std::to_string(queue_capacity));
  }
}

AsyncViewSink::AsyncViewSink(GraphService& graph, FrameEmbedding embedding, http::JsonLog& log,
                             AsyncViewSinkOptions options)
    : graph_(graph),
      embedding_(std::move(embedding)),
      log_(log),
      options_((options.validate(), options)) {
  if (!embedding_) throw std::invalid_argument("AsyncViewSink: embedding is empty");
  thread_ = std::thread([this] { run(); });
}

AsyncViewSink::~AsyncViewSink() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
    stats_.dropped += queue_.size();
    queue_.clear();
  }
  wake_.notify_all();
  thread_.join();
}

void AsyncViewSink::offer(const CameraFrame& frame, const std::optional<MissionSight>& mission) {
  {
    const std::lock_guard lock(mutex_);
    ++stats_.offered;
    if (queue_.size() >= options_.queue_capacity) {
      queue_.pop_front();  // The oldest waiting frame: the newest is worth more.
      ++stats_.dropped;
    }
    queue_.push_back({frame, mission, chain_});
  }
  wake_.notify_one();
}

void AsyncViewSink::flush() {
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [this] { return stopping_ || (queue_.empty() && !busy_); });
}

void AsyncViewSink::break_chain() {
  const std::lock_guard lock(mutex_);
  ++chain_;
}

ViewSinkStats AsyncViewSink::stats() const {
  const std::lock_guard lock(mutex_);
  return stats_;
}

void AsyncViewSink::run() {
  for (;;) {
    Pending pending;
    {
      std::unique_lock lock(mutex_);
      busy_ = false;
      if (queue_.empty()) idle_.notify_all();
      wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (stopping_) {
        idle_.notify_all();
        return;
      }
      pending = std::move(queue_.front());
      queue_.pop_front();
      busy_ = true;
    }
    keep(pending);
  }
}

void AsyncViewSink::keep(const Pending& pending) {
  std::optional<std::vector<float>> embedding;
  try {
    embedding = embedding_(pending.frame);
  } catch (const std::exception& e) {
    log_.warn("a view could not be embedded", {{"error", e.what()}});
  }
  if (!embedding) {  // No pixels (or no simulated view), or the encoder refused the frame.
    const std::lock_guard lock(mutex_);
    ++stats_.failed;
    return;
  }
  if (pending.chain != previous_chain_) {
    previous_.reset();  // Another connection or a pose jump: no odometry edge across it.
    previous_chain_ = pending.chain;
  }
  const CameraFrame& f = pending.frame;
  bool inserted = false;
  try {
    const InsertResult result =
        graph_.insert_view({f.stamp_s, f.camera_pose, *embedding}, previous_, pending.mission)
            .insert;
    if (result.inserted()) {
      previous_ = result.id;
      inserted = true;
    }
  } catch (const std::exception& e) {  // GraphError, DbError: a view is not worth an activity.
    log_.warn("a view was not added to the graph", {{"error", e.what()}});
  }
  const std::lock_guard lock(mutex_);
  ++stats_.embedded;
  if (inserted) ++stats_.inserted;
}

}  // namespace vlpg::server
