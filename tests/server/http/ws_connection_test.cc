// WsConnection on real sockets, both roles: a server connection accepts, a client connection
// (as the service's own clients will use it) handshakes, and the close paths hold their
// limits. One io_context driven by the test thread, so nothing here races.

#include "server/http/ws_connection.h"

#include <gtest/gtest.h>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <memory>
#include <string>
#include <vector>

namespace vlpg::server::http {
namespace {

namespace beast = boost::beast;
namespace net = boost::asio;
using tcp = net::ip::tcp;
using std::chrono::milliseconds;
using Clock = std::chrono::steady_clock;

// A protocol that records what its connection reports.
class Recorder : public std::enable_shared_from_this<Recorder>, private WsHandler {
 public:
  Recorder(tcp::socket&& socket, WsConnectionOptions options)
      : connection(std::move(socket), options, 1, *this) {}

  WsConnection connection;
  bool opened = false;
  bool closed = false;
  std::vector<std::string> texts;
  std::vector<std::string> binaries;

 private:
  void on_open() override { opened = true; }
  void on_text(std::string text) override { texts.push_back(std::move(text)); }
  void on_binary(std::string data) override { binaries.push_back(std::move(data)); }
  void on_closed() override { closed = true; }
};

class WsConnectionTest : public ::testing::Test {
 protected:
  WsConnectionTest() : acceptor_(ioc_, tcp::endpoint(net::ip::make_address("127.0.0.1"), 0)) {}

  // Runs the io_context until 'done' holds or 'timeout' passes; returns whether it held.
  template <typename Done>
  bool run_until(Done done, milliseconds timeout = milliseconds(5000)) {
    const auto deadline = Clock::now() + timeout;
    while (!done() && Clock::now() < deadline) ioc_.run_one_for(milliseconds(10));
    return done();
  }

  // Accepts one connection, reads its upgrade request and hands it to a server Recorder.
  void serve(WsConnectionOptions options) {
    acceptor_.async_accept([this, options](beast::error_code ec, tcp::socket socket) {
      ASSERT_FALSE(ec) << ec.message();
      incoming_ = std::make_shared<tcp::socket>(std::move(socket));
      beast::http::async_read(
          *incoming_, buffer_, request_, [this, options](beast::error_code e, std::size_t) {
            ASSERT_FALSE(e) << e.message();
            server_ = std::make_shared<Recorder>(std::move(*incoming_), options);
            server_->connection.accept(server_, request_, "test.v1");
          });
    });
  }

  // A client WsConnection connected to the acceptor.
  std::shared_ptr<Recorder> connect_client(WsConnectionOptions options) {
    tcp::socket socket(ioc_);
    socket.connect(acceptor_.local_endpoint());
    auto client = std::make_shared<Recorder>(std::move(socket), options);
    client->connection.handshake(client, "127.0.0.1", "/ws", [](auto& request) {
      request.set(beast::http::field::sec_websocket_protocol, "test.v1");
    });
    return client;
  }

  net::io_context ioc_;
  tcp::acceptor acceptor_;
  std::shared_ptr<tcp::socket> incoming_;
  beast::flat_buffer buffer_;
  beast::http::request<beast::http::string_body> request_;
  std::shared_ptr<Recorder> server_;
};

TEST_F(WsConnectionTest, AClientAndAServerConnectionExchangeFramesAndClose) {
  serve({});
  const auto client = connect_client({});
  ASSERT_TRUE(run_until([&] { return client->opened && server_ && server_->opened; }));
  EXPECT_EQ(client->connection.response()[beast::http::field::sec_websocket_protocol], "test.v1");
  EXPECT_EQ(client->connection.response()[beast::http::field::server].substr(0, 9), "vlpg-nav/");
  EXPECT_TRUE(client->connection.send(text_frame("hello")));
  WsFrame binary;
  binary.head = "\x01";
  binary.body = std::make_shared<const std::string>("payload");
  binary.binary = true;
  EXPECT_TRUE(client->connection.send(std::move(binary)));
  ASSERT_TRUE(run_until([&] { return server_->binaries.size() == 1; }));
  EXPECT_EQ(server_->texts, (std::vector<std::string>{"hello"}));
  EXPECT_EQ(server_->binaries[0], "\x01payload");  // Head and body in one frame.

  // The explaining frame goes out before the close frame; both sides end.
  server_->connection.close(4002, "bye", text_frame("why"));
  EXPECT_FALSE(server_->connection.open());
  EXPECT_TRUE(server_->connection.send(text_frame("dropped")));  // Not open: dropped.
  ASSERT_TRUE(run_until([&] { return client->closed && server_->closed; }));
  EXPECT_EQ(client->texts, (std::vector<std::string>{"why"}));
  EXPECT_EQ(client->connection.peer_close_code(), 4002);
}

TEST_F(WsConnectionTest, SendRefusesOneFrameOverTheQueueLimit) {
  WsConnectionOptions options;
  options.send_queue_limit = 2;
  serve(options);
  const auto client = connect_client({});
  ASSERT_TRUE(run_until([&] { return client->opened && server_ && server_->opened; }));
  // The first frame is written at once (in flight, not queued); two more fill the queue.
  EXPECT_TRUE(server_->connection.send(text_frame("1")));
  EXPECT_TRUE(server_->connection.send(text_frame("2")));
  EXPECT_TRUE(server_->connection.send(text_frame("3")));
  EXPECT_FALSE(server_->connection.send(text_frame("4")));
  ASSERT_TRUE(run_until([&] { return client->texts.size() == 3; }));
  EXPECT_EQ(client->texts, (std::vector<std::string>{"1", "2", "3"}));
}

// A viewer that only watches sends nothing: the pings keep it (Beast's server default, which
// the endpoints had before this class), while a peer that stops answering is timed out.
TEST_F(WsConnectionTest, AQuietPeerThatAnswersPingsStays) {
  WsConnectionOptions options;
  options.idle_timeout = std::chrono::seconds(1);
  serve(options);
  const auto client = connect_client({});  // Reads (so answers pings), never sends.
  ASSERT_TRUE(run_until([&] { return client->opened && server_ && server_->opened; }));
  run_until([] { return false; }, milliseconds(2500));
  EXPECT_FALSE(server_->closed);
  EXPECT_TRUE(server_->connection.open());
}

// Issue 14.5: a peer that stopped reading must not keep the connection after close() until
// the idle timeout, with the close frame stuck behind the unsent data.
TEST_F(WsConnectionTest, AClosedPeerThatDoesNotReadIsStoppedAfterTheGrace) {
  WsConnectionOptions options;
  options.close_grace = milliseconds(300);
  options.idle_timeout = std::chrono::seconds(60);
  options.send_queue_limit = 100000;
  serve(options);
  // A Beast client that completes the handshake and then never reads, with a small buffer.
  beast::websocket::stream<beast::tcp_stream> stalled(ioc_);
  auto& socket = beast::get_lowest_layer(stalled).socket();
  socket.open(tcp::v4());
  socket.set_option(net::socket_base::receive_buffer_size(4096));
  socket.connect(acceptor_.local_endpoint());
  bool handshaken = false;
  stalled.set_option(beast::websocket::stream_base::decorator(
      [](auto& request) { request.set(beast::http::field::sec_websocket_protocol, "test.v1"); }));
  stalled.async_handshake("127.0.0.1", "/ws", [&](beast::error_code ec) {
    ASSERT_FALSE(ec) << ec.message();
    handshaken = true;
  });
  ASSERT_TRUE(run_until([&] { return handshaken && server_ && server_->opened; }));

  const auto payload = std::make_shared<const std::string>(64 * 1024, 'x');
  for (int i = 0; i < 200; ++i) ASSERT_TRUE(server_->connection.send(text_frame(payload)));
  run_until([] { return false; }, milliseconds(300));  // The socket buffers fill; writes stall.
  ASSERT_FALSE(server_->closed);

  const auto closed_at = Clock::now();
  server_->connection.close(4008, "too far behind");
  ASSERT_TRUE(run_until([&] { return server_->closed; }, milliseconds(5000)));
  const auto took = std::chrono::duration_cast<milliseconds>(Clock::now() - closed_at);
  EXPECT_GE(took.count(), 250);   // It had its grace ...
  EXPECT_LT(took.count(), 2000);  // ... and not the 60 s idle timeout.
}

}  // namespace
}  // namespace vlpg::server::http
