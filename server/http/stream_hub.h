#ifndef VLPG_SERVER_HTTP_STREAM_HUB_H_
#define VLPG_SERVER_HTTP_STREAM_HUB_H_

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <unordered_map>
#include <vector>

#include "server/http/stream_topic.h"

namespace vlpg::server::http {

class WebsocketSession;

struct StreamHubOptions {
  // Sequenced messages (events, graph) a client may have queued and unsent; one more closes
  // it with kCloseTooFarBehind. >= 1.
  std::size_t event_queue_limit = 1024;

  // Throws std::invalid_argument naming the field when a value is out of range.
  void validate() const;
};

// WebSocket close code for a client whose sequenced queue overflowed: it should reconnect and
// resync from REST by seq (4000-4999 are application codes, RFC 6455 7.4.2).
inline constexpr std::uint16_t kCloseTooFarBehind = 4008;

// Another protocol's view of the stream (the Foxglove endpoint): it receives every publish as
// JSON, before the dashboard sessions get theirs. on_publish runs on the publisher's thread,
// possibly under the publisher's locks, so it must neither block nor call back into the
// publisher; 'seq' is set for the sequenced topics only.
class StreamObserver {
 public:
  virtual ~StreamObserver() = default;
  virtual void on_publish(StreamTopic topic, std::optional<std::uint64_t> seq,
                          const nlohmann::json& data) = 0;
  // Its connected clients; they count in StreamHub::clients() (frames are only rendered
  // while someone watches).
  virtual std::size_t clients() const = 0;
  // Closes its clients with 1001 (going away); for shutdown.
  virtual void close_all() = 0;
};

// The dashboard stream's shared state (Beast chat-multi's shared_state): the connected
// WebSocket sessions and what they were sent. publish() is thread-safe and never blocks on a
// client: it snapshots the sessions under the lock and hands each subscriber the message,
// which the session queues on its own strand.
//
// Each client receives text frames {"topic": "pose", "data": <payload>} for latest-only
// topics and {"topic": "events", "seq": <seq>, "data": <payload>} for sequenced ones.
class StreamHub {
 public:
  explicit StreamHub(StreamHubOptions options);

  const StreamHubOptions& options() const { return options_; }

  // Publishes 'data' on the latest-only 'topic' (pose, map, frame). Throws
  // std::invalid_argument for a sequenced topic.
  void publish(StreamTopic topic, const nlohmann::json& data);
  // Publishes 'data' with 'seq' on the sequenced 'topic' (events, graph). The publisher keeps
  // 'seq' increasing per topic. Throws std::invalid_argument for a latest-only topic.
  void publish(StreamTopic topic, std::uint64_t seq, const nlohmann::json& data);

  // Hands every later publish to 'observer' too. The hub keeps a weak reference: the owner
  // keeps the observer alive and may destroy it while the hub lives. Thread-safe.
  void add_observer(const std::shared_ptr<StreamObserver>& observer);

  // Closes every session and every observer's clients with 1001 (going away); for shutdown.
  void close_all();

  // Dashboard sessions plus the observers' clients.
  std::size_t clients() const;
  // Latest-only messages replaced before they were sent, per topic and in total.
  std::uint64_t dropped(StreamTopic topic) const;
  std::uint64_t dropped_total() const;
  // Clients closed with kCloseTooFarBehind.
  std::uint64_t closed_too_far_behind() const { return closed_behind_.load(); }
  // Messages handed to sessions, all topics.
  std::uint64_t published() const { return published_.load(); }

  // For WebsocketSession.
  void join(const std::shared_ptr<WebsocketSession>& session);
  void leave(WebsocketSession* session);
  void count_dropped(StreamTopic topic);
  void count_closed_too_far_behind() { closed_behind_.fetch_add(1); }

 private:
  void broadcast(StreamTopic topic, std::shared_ptr<const std::string> message);
  void notify_observers(StreamTopic topic, std::optional<std::uint64_t> seq,
                        const nlohmann::json& data);
  std::vector<std::shared_ptr<StreamObserver>> live_observers() const;

  StreamHubOptions options_;
  mutable std::mutex mutex_;
  std::unordered_map<WebsocketSession*, std::weak_ptr<WebsocketSession>> sessions_;
  std::vector<std::weak_ptr<StreamObserver>> observers_;
  std::array<std::atomic<std::uint64_t>, kStreamTopicCount> dropped_{};
  std::atomic<std::uint64_t> closed_behind_{0};
  std::atomic<std::uint64_t> published_{0};
};

}  // namespace vlpg::server::http

#endif  // VLPG_SERVER_HTTP_STREAM_HUB_H_
