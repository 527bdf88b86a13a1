// The one outbox policy of the three WebSocket endpoints, without sockets.

#include "server/http/ws_outbox.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace vlpg::server::http {
namespace {

WsFrame keyed(const std::string& text, std::size_t key) {
  WsFrame frame = text_frame(text);
  frame.key = key;
  return frame;
}

// Pops everything, as the writer would.
std::vector<std::string> drain(WsOutbox& outbox) {
  std::vector<std::string> sent;
  while (std::optional<WsFrame> frame = outbox.pop()) sent.push_back(*frame->body);
  return sent;
}

TEST(WsOutboxTest, QueuedFramesGoOutInOrderUpToTheLimit) {
  WsOutbox outbox(3, 0);
  EXPECT_TRUE(outbox.push(text_frame("a")));
  EXPECT_TRUE(outbox.push(text_frame("b")));
  EXPECT_TRUE(outbox.push(text_frame("c")));
  EXPECT_FALSE(outbox.push(text_frame("d")));  // Refused: the protocol chooses the close.
  EXPECT_EQ(outbox.queued(), 3u);
  EXPECT_EQ(drain(outbox), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_TRUE(outbox.empty());
  EXPECT_TRUE(outbox.push(text_frame("e")));  // Room again once written.
  EXPECT_THROW(WsOutbox(0, 1), std::invalid_argument);
}

TEST(WsOutboxTest, ALatestOnlySlotKeepsTheNewestFrameAtTheOldestPlace) {
  WsOutbox outbox(8, 2);
  EXPECT_FALSE(outbox.put_latest(0, text_frame("pose 1")));
  EXPECT_TRUE(outbox.push(text_frame("event 1")));
  EXPECT_TRUE(outbox.put_latest(0, text_frame("pose 2")));  // Replaces pose 1 ...
  EXPECT_FALSE(outbox.put_latest(1, text_frame("map 1")));
  EXPECT_TRUE(outbox.put_latest(0, text_frame("pose 3")));
  EXPECT_EQ(outbox.queued(), 1u);  // Slots do not count against the limit.
  // ... and goes out where pose 1 was queued, before the event.
  EXPECT_EQ(drain(outbox), (std::vector<std::string>{"pose 3", "event 1", "map 1"}));
  EXPECT_FALSE(outbox.put_latest(0, text_frame("pose 4")));  // Sent slots start afresh.
  EXPECT_EQ(drain(outbox), (std::vector<std::string>{"pose 4"}));
  EXPECT_THROW(outbox.put_latest(2, text_frame("x")), std::out_of_range);
}

TEST(WsOutboxTest, DiscardDropsAKeysQueuedFramesAndItsSlot) {
  WsOutbox outbox(2, 3);
  EXPECT_TRUE(outbox.push(keyed("event of 1", 1)));
  EXPECT_TRUE(outbox.push(keyed("event of 2", 2)));
  outbox.put_latest(1, keyed("image of 1", 1));
  outbox.put_latest(2, keyed("image of 2", 2));
  outbox.discard(1);
  EXPECT_EQ(outbox.queued(), 1u);
  EXPECT_TRUE(outbox.push(keyed("later event of 1", 1)));            // The discarded frame's room.
  EXPECT_FALSE(outbox.put_latest(1, keyed("later image of 1", 1)));  // An empty slot again.
  EXPECT_EQ(drain(outbox), (std::vector<std::string>{"event of 2", "image of 2", "later event of 1",
                                                     "later image of 1"}));
}

TEST(WsOutboxTest, ClearDropsEverything) {
  WsOutbox outbox(4, 1);
  outbox.push(text_frame("a"));
  outbox.put_latest(0, text_frame("b"));
  outbox.clear();
  EXPECT_TRUE(outbox.empty());
  EXPECT_EQ(outbox.queued(), 0u);
  EXPECT_FALSE(outbox.pop());
  EXPECT_FALSE(outbox.put_latest(0, text_frame("c")));  // Nothing left to replace.
}

}  // namespace
}  // namespace vlpg::server::http
