// FoxgloveSession and FoxgloveBridge in process, through a real HttpServer, StreamHub and a
// WebSocket client with a small receive buffer: what a slow Foxglove client gets.

#include "server/foxglove/foxglove_session.h"

#include <gtest/gtest.h>

#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <thread>

#include "server/foxglove/foxglove_endpoint.h"
#include "server/http/http_server.h"

namespace vlpg::server::foxglove {
namespace {

namespace beast = boost::beast;
namespace net = boost::asio;
using nlohmann::json;
using std::chrono::milliseconds;

// A blocking Foxglove client: text frames as JSON, binary Message Data frames split.
class Client {
 public:
  struct Frame {
    bool binary = false;
    json text;
    std::uint32_t subscription = 0;
    std::uint64_t timestamp_ns = 0;
    json payload;
  };

  Client(unsigned short port, int receive_buffer_bytes) : ws_(ioc_) {
    auto& socket = beast::get_lowest_layer(ws_).socket();
    socket.open(net::ip::tcp::v4());
    socket.set_option(net::socket_base::receive_buffer_size(receive_buffer_bytes));
    beast::get_lowest_layer(ws_).connect({net::ip::make_address("127.0.0.1"), port});
    ws_.set_option(beast::websocket::stream_base::decorator([](beast::websocket::request_type& r) {
      r.set(beast::http::field::sec_websocket_protocol, kSubprotocol);
    }));
    ws_.handshake("127.0.0.1", kFoxglovePath);
  }

  void send(const json& message) {
    ws_.text(true);
    ws_.write(net::buffer(message.dump()));
  }

  Frame read() {
    beast::flat_buffer buffer;
    ws_.read(buffer);
    const std::string data = beast::buffers_to_string(buffer.data());
    Frame f;
    f.binary = ws_.got_binary();
    if (!f.binary) {
      f.text = json::parse(data);
      return f;
    }
    for (int i = 0; i < 4; ++i) {
      f.subscription |= std::uint32_t{static_cast<unsigned char>(data[1 + i])} << (8 * i);
    }
    for (int i = 0; i < 8; ++i) {
      f.timestamp_ns |= std::uint64_t{static_cast<unsigned char>(data[5 + i])} << (8 * i);
    }
    f.payload = json::parse(data.substr(kMessageDataHeaderBytes));
    return f;
  }

 private:
  net::io_context ioc_;
  beast::websocket::stream<beast::tcp_stream> ws_;
};

class FoxgloveSessionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    hub_ = std::make_shared<http::StreamHub>(http::StreamHubOptions{});
    FoxgloveBridge::Hooks hooks;
    hooks.map = [] {
      return std::make_shared<const OccupancyGrid>(
          OccupancyGrid::filled(8, 4, 0.05, Pose2{0.0, 0.0, 0.0}, 0));
    };
    hooks.nodes = [] { return std::vector<Node>{}; };
    bridge_ = std::make_shared<FoxgloveBridge>(std::move(hooks), FoxgloveBridgeOptions{}, log_);
    hub_->add_observer(bridge_);
    http::HttpServerOptions options;
    options.port = 0;
    server_.emplace(options, router_, metrics_, hub_, log_);
    add_foxglove_endpoint(*server_, bridge_, ServeOptions{});
    port_ = server_->listen();
    thread_ = std::thread([this] { server_->run([](std::string_view) {}); });
  }
  void TearDown() override {
    server_->stop();
    thread_.join();
  }
  template <typename Predicate>
  void wait_until(Predicate ready) {
    for (int i = 0; i < 1000 && !ready(); ++i) std::this_thread::sleep_for(milliseconds(2));
    ASSERT_TRUE(ready());
  }
  void publish_frame(int i, const std::string& jpeg) {
    hub_->publish(http::StreamTopic::kFrame,
                  json{{"stamp", i}, {"jpeg", jpeg}, {"detection", nullptr}});
  }

  http::Router router_{""};
  http::MetricsRegistry metrics_;
  std::ostringstream log_text_;
  http::JsonLog log_{log_text_};
  std::shared_ptr<http::StreamHub> hub_;
  std::shared_ptr<FoxgloveBridge> bridge_;
  std::optional<http::HttpServer> server_;
  std::thread thread_;
  unsigned short port_ = 0;
};

TEST_F(FoxgloveSessionTest, ASlowClientGetsTheNewestFramesInOrderAndStaysConnected) {
  Client slow(port_, 4096);
  EXPECT_EQ(slow.read().text["op"], "serverInfo");
  EXPECT_EQ(slow.read().text["op"], "advertise");
  wait_until([&] { return hub_->clients() == 1; });  // The session joined: frames are made.
  const std::string jpeg(4096, 'A');
  publish_frame(0, jpeg);
  wait_until([&] { return bridge_->latest(Channel::kImage).has_value(); });
  slow.send({{"op", "subscribe"},
             {"subscriptions", {{{"id", 7}, {"channelId", channel_id(Channel::kImage)}}}}});
  const Client::Frame latched = slow.read();  // The newest frame, sent on subscribing.
  ASSERT_TRUE(latched.binary);
  EXPECT_EQ(latched.subscription, 7u);
  EXPECT_EQ(latched.timestamp_ns, 0u);
  constexpr int kCount = 2000;
  for (int i = 1; i < kCount; ++i) publish_frame(i, jpeg);
  std::uint64_t last = 0;
  int received = 0;
  while (last < static_cast<std::uint64_t>(kCount - 1) * 1000000000u) {
    const Client::Frame f = slow.read();
    ASSERT_TRUE(f.binary) << f.text.dump();
    EXPECT_GT(f.timestamp_ns, last);  // Newer each time, never repeated.
    EXPECT_EQ(f.payload["format"], "jpeg");
    last = f.timestamp_ns;
    ++received;
  }
  EXPECT_LT(received, kCount - 1);  // The rest was replaced while the client was behind.
}

TEST_F(FoxgloveSessionTest, AMalformedMessageGetsAStatusErrorAndTheSessionGoesOn) {
  Client client(port_, 65536);
  client.read();
  client.read();
  client.send({{"op", "subscribe"}, {"subscriptions", "all"}});
  const json status = client.read().text;
  EXPECT_EQ(status["op"], "status");
  EXPECT_EQ(status["level"], 2);
  EXPECT_EQ(status["message"], "subscribe: subscriptions must be an array");
  client.send({{"op", "subscribe"},
               {"subscriptions", {{{"id", 1}, {"channelId", channel_id(Channel::kMap)}}}}});
  const Client::Frame map = client.read();  // The latched map.
  ASSERT_TRUE(map.binary);
  EXPECT_EQ(map.payload["column_count"], 8);
}

// Issue 14.4: one message naming 1100 unknown channels gets one status, not 1100 (which
// overflowed the reply queue and closed a client that reads promptly with 1008).
TEST_F(FoxgloveSessionTest, OneBadMessageGetsOneStatusHoweverManyEntriesItRefuses) {
  Client client(port_, 65536);
  client.read();
  client.read();
  // The next text frame, past any Message Data.
  const auto next_status = [&client] {
    Client::Frame f = client.read();
    while (f.binary) f = client.read();
    return f.text;
  };
  json subscriptions = json::array();
  for (int i = 0; i < 1100; ++i) subscriptions.push_back({{"id", i}, {"channelId", 1000 + i}});
  subscriptions.push_back({{"id", 5000}, {"channelId", channel_id(Channel::kMap)}});
  client.send({{"op", "subscribe"}, {"subscriptions", subscriptions}});
  json status = next_status();
  EXPECT_EQ(status["op"], "status");
  EXPECT_EQ(status["level"], 2);
  const std::string message = status["message"];
  EXPECT_EQ(message.rfind("subscribe: 1100 of 1101 entries refused: no channel 1000; no channel "
                          "1001;",
                          0),
            0u)
      << message;
  EXPECT_NE(message.find("; and 1092 more"), std::string::npos) << message;

  json ids = json::array();
  for (int i = 0; i < 1100; ++i) ids.push_back(100000 + i);
  client.send({{"op", "unsubscribe"}, {"subscriptionIds", ids}});
  status = next_status();
  EXPECT_EQ(status["message"].get<std::string>().rfind("unsubscribe: 1100 of 1100 entries", 0), 0u)
      << status.dump();
  // One bad entry reads as before; and it is the next status, so no others were queued.
  client.send({{"op", "unsubscribe"}, {"subscriptionIds", {424242}}});
  EXPECT_EQ(next_status()["message"], "unsubscribe: no subscription 424242");
  // Still subscribed to the map, which the bad entries did not disturb.
  client.send({{"op", "unsubscribe"}, {"subscriptionIds", {5000}}});
  client.send({{"op", "subscribe"},
               {"subscriptions", {{{"id", 6000}, {"channelId", channel_id(Channel::kMap)}}}}});
  const Client::Frame map = client.read();
  ASSERT_TRUE(map.binary);
  EXPECT_EQ(map.subscription, 6000u);
}

}  // namespace
}  // namespace vlpg::server::foxglove
