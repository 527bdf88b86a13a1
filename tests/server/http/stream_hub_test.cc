// StreamHub and WebsocketSession in process, through a real HttpServer and a real WebSocket
// client: the C++ publishing API the mission controller uses.

#include "server/http/stream_hub.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>
#include <vector>

#include "server/http/http_server.h"
#include "server/http/ws_connection.h"
#include "tests/api/api_client.h"

namespace vlpg::server::http {
namespace {

using nlohmann::json;
using std::chrono::milliseconds;

class StreamHubTest : public ::testing::Test {
 protected:
  void start(std::size_t event_queue_limit) {
    hub_ = std::make_shared<StreamHub>(StreamHubOptions{event_queue_limit});
    HttpServerOptions options;
    options.port = 0;
    server_.emplace(options, router_, metrics_, hub_, log_);
    port_ = server_->listen();
    thread_ = std::thread([this] { server_->run([](std::string_view) {}); });
  }
  void TearDown() override {
    if (server_) server_->stop();
    if (thread_.joinable()) thread_.join();
  }
  // Waits until the hub counts 'n' clients (a session joins once its handshake completed).
  void wait_for_clients(std::size_t n) {
    for (int i = 0; i < 500 && hub_->clients() != n; ++i) {
      std::this_thread::sleep_for(milliseconds(2));
    }
    ASSERT_EQ(hub_->clients(), n);
  }

  Router router_{""};
  MetricsRegistry metrics_;
  std::ostringstream log_text_;
  JsonLog log_{log_text_};
  std::shared_ptr<StreamHub> hub_;
  std::optional<HttpServer> server_;
  std::thread thread_;
  unsigned short port_ = 0;
};

TEST_F(StreamHubTest, PublishRejectsTheWrongKindOfTopic) {
  start(16);
  EXPECT_THROW(hub_->publish(StreamTopic::kEvents, json{{"a", 1}}), std::invalid_argument);
  EXPECT_THROW(hub_->publish(StreamTopic::kPose, 1, json{{"a", 1}}), std::invalid_argument);
  EXPECT_THROW(StreamHub(StreamHubOptions{0}), std::invalid_argument);
}

TEST_F(StreamHubTest, EventsArriveInOrderWithTheirSeq) {
  start(1024);
  testing::StreamClient client(port_);
  ASSERT_EQ(client.subscribe({"events", "pose"})["type"], "subscribed");
  wait_for_clients(1);
  for (std::uint64_t seq = 1; seq <= 100; ++seq) {
    hub_->publish(StreamTopic::kEvents, seq, json{{"state", "executing"}, {"i", seq}});
  }
  hub_->publish(StreamTopic::kPose, json{{"x", 1.5}});
  for (std::uint64_t seq = 1; seq <= 100; ++seq) {
    const auto m = client.read(milliseconds(5000));
    ASSERT_TRUE(m);
    EXPECT_EQ((*m)["topic"], "events");
    EXPECT_EQ((*m)["seq"], seq);
    EXPECT_EQ((*m)["data"]["i"], seq);
  }
  const auto pose = client.read(milliseconds(5000));
  ASSERT_TRUE(pose);
  EXPECT_EQ(*pose, (json{{"topic", "pose"}, {"data", {{"x", 1.5}}}}));
  EXPECT_EQ(hub_->dropped_total(), 0u);
}

TEST_F(StreamHubTest, AClientTooFarBehindOnEventsIsClosedWith4008) {
  start(64);
  testing::StreamClient slow(port_, 4096);
  ASSERT_EQ(slow.subscribe({"events"})["type"], "subscribed");
  wait_for_clients(1);
  const std::string padding(4096, 'x');  // Fills the socket buffers quickly.
  // Paced so that writes progress until the client's socket is full (a burst of more than
  // the limit faster than one write completes would overflow even a fast client).
  for (std::uint64_t seq = 1; seq <= 20000 && hub_->closed_too_far_behind() == 0; ++seq) {
    hub_->publish(StreamTopic::kEvents, seq, json{{"pad", padding}});
    std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
  ASSERT_EQ(hub_->closed_too_far_behind(), 1u);
  // What was sent before the overflow arrives in order, then the close frame with 4008.
  std::uint64_t expected = 1;
  while (const auto m = slow.read(milliseconds(5000))) {
    EXPECT_EQ((*m)["seq"], expected++);
  }
  EXPECT_GT(expected, 1u);
  EXPECT_EQ(slow.close_code(), kCloseTooFarBehind);
  wait_for_clients(0);
}

// Issue 14.5: closed with 4008, a client that does not read must not stay connected (and
// counted in vlpg_ws_clients) until the idle timeout, its close frame stuck behind the unsent
// data: the socket stops after the close grace.
TEST_F(StreamHubTest, AClientClosedWith4008ThatDoesNotReadIsGoneAfterTheGrace) {
  start(64);
  testing::StreamClient stalled(port_, 4096);
  ASSERT_EQ(stalled.subscribe({"events"})["type"], "subscribed");
  wait_for_clients(1);
  const std::string padding(4096, 'x');
  for (std::uint64_t seq = 1; seq <= 20000 && hub_->closed_too_far_behind() == 0; ++seq) {
    hub_->publish(StreamTopic::kEvents, seq, json{{"pad", padding}});
    std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
  ASSERT_EQ(hub_->closed_too_far_behind(), 1u);
  const auto closed_at = std::chrono::steady_clock::now();
  const auto waited = [&closed_at] { return std::chrono::steady_clock::now() - closed_at; };
  // The client reads nothing more; the service's idle timeout is 60 s.
  while (hub_->clients() != 0 && waited() < std::chrono::seconds(20)) {
    std::this_thread::sleep_for(milliseconds(10));
  }
  EXPECT_EQ(hub_->clients(), 0u);
  EXPECT_LT(waited(), WsConnectionOptions{}.close_grace + std::chrono::seconds(2));
}

TEST_F(StreamHubTest, LatestOnlyTopicsKeepOneMessagePerTopicForASlowClient) {
  start(64);
  testing::StreamClient slow(port_, 4096);
  ASSERT_EQ(slow.subscribe({"pose", "frame"})["type"], "subscribed");
  wait_for_clients(1);
  const std::string padding(4096, 'x');
  constexpr int kCount = 3000;
  for (int i = 0; i < kCount; ++i) {
    hub_->publish(StreamTopic::kPose, json{{"i", i}, {"pad", padding}});
  }
  hub_->publish(StreamTopic::kFrame, json{{"jpeg", "..."}});
  // Never closed for latest-only traffic, however slow; the rest was replaced and counted.
  int last = -1;
  int received = 0;
  bool frame = false;
  while (last < kCount - 1 || !frame) {
    const auto m = slow.read(milliseconds(5000));
    ASSERT_TRUE(m) << "last pose " << last;
    if ((*m)["topic"] == "frame") {
      frame = true;
      continue;
    }
    EXPECT_GT((*m)["data"]["i"].get<int>(), last);  // Newer each time, never repeated.
    last = (*m)["data"]["i"].get<int>();
    ++received;
  }
  EXPECT_EQ(hub_->dropped(StreamTopic::kPose), static_cast<std::uint64_t>(kCount - received));
  EXPECT_GT(hub_->dropped(StreamTopic::kPose), 0u);
  EXPECT_EQ(hub_->dropped(StreamTopic::kFrame), 0u);
  EXPECT_EQ(hub_->closed_too_far_behind(), 0u);
}

TEST_F(StreamHubTest, ShutdownClosesClientsWithGoingAway) {
  start(64);
  testing::StreamClient client(port_);
  ASSERT_EQ(client.subscribe({"events"})["type"], "subscribed");
  wait_for_clients(1);
  server_->stop();
  EXPECT_FALSE(client.read(milliseconds(5000)));
  EXPECT_EQ(client.close_code(), 1001);
}

// What the Foxglove bridge relies on: every publish as JSON with its seq, its clients counted
// (frames are rendered only while someone watches), shutdown passed on, no ownership.
class RecordingObserver : public StreamObserver {
 public:
  void on_publish(StreamTopic topic, std::optional<std::uint64_t> seq, const json& data) override {
    seen.push_back({topic, seq, data});
  }
  std::size_t clients() const override { return 3; }
  void close_all() override { ++closed; }

  struct Seen {
    StreamTopic topic;
    std::optional<std::uint64_t> seq;
    json data;
  };
  std::vector<Seen> seen;
  int closed = 0;
};

TEST(StreamHubObserverTest, ObserversSeeEveryPublishAndCountAsClients) {
  StreamHub hub(StreamHubOptions{});
  auto observer = std::make_shared<RecordingObserver>();
  hub.add_observer(observer);
  hub.publish(StreamTopic::kPose, json{{"x", 1}});
  hub.publish(StreamTopic::kEvents, 7, json{{"type", "accepted"}});
  ASSERT_EQ(observer->seen.size(), 2u);
  EXPECT_EQ(observer->seen[0].topic, StreamTopic::kPose);
  EXPECT_EQ(observer->seen[0].seq, std::nullopt);
  EXPECT_EQ(observer->seen[1].seq, 7u);
  EXPECT_EQ(observer->seen[1].data["type"], "accepted");
  EXPECT_EQ(hub.clients(), 3u);
  hub.close_all();
  EXPECT_EQ(observer->closed, 1);
  const std::weak_ptr<RecordingObserver> weak = observer;
  observer.reset();
  EXPECT_TRUE(weak.expired());                      // The hub does not keep it alive...
  hub.publish(StreamTopic::kPose, json{{"x", 2}});  // ...and publishes on without it.
  EXPECT_EQ(hub.clients(), 0u);
}

}  // namespace
}  // namespace vlpg::server::http
