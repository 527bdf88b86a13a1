#ifndef VLPG_SERVER_HTTP_WS_OUTBOX_H_
#define VLPG_SERVER_HTTP_WS_OUTBOX_H_

#include <cstddef>
#include <deque>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace vlpg::server::http {

// One WebSocket message to send: 'head' then 'body' in one frame (the head is Foxglove's
// Message Data header, empty elsewhere; the body is shared by every client it goes to).
struct WsFrame {
  static constexpr std::size_t kNoKey = std::numeric_limits<std::size_t>::max();

  std::shared_ptr<const std::string> body;
  std::string head;
  bool binary = false;
  std::size_t key = kNoKey;  // What WsOutbox::discard() matches: a topic or channel index.
};

// A text frame of 'body' alone.
WsFrame text_frame(std::shared_ptr<const std::string> body);
WsFrame text_frame(std::string body);

// What a WebSocket connection has yet to send, under one policy: every frame of a latest-only
// slot replaces the unsent one before it (a slow client gets the newest pose, not all of them)
// and goes out where that slot's oldest unsent frame was queued; every other frame waits in a
// FIFO bounded by 'queue_limit', and one more is refused, so a client that does not read
// holds bounded memory and its protocol chooses how to close it. Not thread-safe: it lives
// on its connection's strand.
class WsOutbox {
 public:
  // 'slot_count' latest-only slots (0 .. slot_count - 1); 'queue_limit' >= 1 queued frames.
  // Throws std::invalid_argument for a zero 'queue_limit'.
  WsOutbox(std::size_t queue_limit, std::size_t slot_count);

  // Queues 'frame'. Returns false, queueing nothing, when 'queue_limit' frames wait already.
  bool push(WsFrame frame);
  // Puts 'frame' in latest-only 'slot' (< slot_count). Returns true when it replaced an
  // unsent frame, which is then never sent.
  bool put_latest(std::size_t slot, WsFrame frame);
  // The next frame to write, if any.
  std::optional<WsFrame> pop();
  // Drops every unsent frame whose key is 'key' and the frame in slot 'key', if there is one.
  void discard(std::size_t key);
  void clear();

  bool empty() const { return entries_.empty(); }
  std::size_t queued() const { return queued_; }  // FIFO frames, slots not counted.

 private:
  // A queued frame, or a marker for the frame in slots_[slot].
  struct Entry {
    bool marker = false;
    std::size_t slot = 0;
    WsFrame frame;
  };

  std::size_t queue_limit_;
  std::deque<Entry> entries_;
  std::vector<std::optional<WsFrame>> slots_;
  std::size_t queued_ = 0;  // Non-marker entries.
};

}  // namespace vlpg::server::http

#endif  // VLPG_SERVER_HTTP_WS_OUTBOX_H_
