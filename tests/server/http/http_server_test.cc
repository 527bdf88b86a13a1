// HttpServer in process: extra WebSocket endpoints (the robot link's hook) and shutdown.

#include "server/http/http_server.h"

#include <gtest/gtest.h>

#include <atomic>
#include <boost/beast/core/buffers_to_string.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <sstream>
#include <thread>

#include "server/http/websocket_upgrade.h"
#include "tests/api/api_client.h"

namespace vlpg::server::http {
namespace {

namespace beast = boost::beast;
namespace net = boost::asio;
using tcp = net::ip::tcp;

class HttpServerTest : public ::testing::Test {
 protected:
  void start() {
    server_.emplace(HttpServerOptions{.port = 0}, router_, metrics_, hub_, log_);
    // An echo endpoint standing in for the robot link: accepts, echoes one message, closes.
    // (Blocking on the I/O thread is fine for a test, not for a real session.)
    server_->add_websocket_endpoint("/api/v1/echo", RouteAccess::kMutating,
                                    [this](UpgradedConnection&& c) {
                                      beast::websocket::stream<tcp::socket> ws(std::move(c.socket));
                                      beast::error_code ec;
                                      ws.accept(c.request, ec);
                                      beast::flat_buffer buffer;
                                      if (!ec) ws.read(buffer, ec);
                                      if (!ec) ws.write(buffer.data(), ec);
                                      if (!ec) ws.close(beast::websocket::close_code::normal, ec);
                                      ++echoed_;
                                    });
    port_ = server_->listen();
    thread_ = std::thread([this] {
      server_->run([this](std::string_view reason) { stop_reason_ = std::string(reason); });
    });
  }
  void TearDown() override {
    if (server_) server_->stop();
    if (thread_.joinable()) thread_.join();
  }

  // The status of a raw upgrade request for 'path' with 'authorization'.
  unsigned upgrade_status(const std::string& path, const std::string& authorization) {
    testing::ApiClient client(port_);
    return client
        .raw("GET " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: Upgrade\r\n" +
             "Upgrade: websocket\r\nSec-WebSocket-Version: 13\r\n" +
             "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n" + authorization + "\r\n")
        .status;
  }

  // Connects to 'path' with 'token' and sends "ping"; returns the echo, or "refused".
  std::string echo(const std::string& path, const std::string& token) {
    net::io_context ioc;
    beast::websocket::stream<tcp::socket> ws(ioc);
    ws.next_layer().connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), port_));
    ws.set_option(
        beast::websocket::stream_base::decorator([token](beast::websocket::request_type& req) {
          if (!token.empty()) req.set(beast::http::field::authorization, "Bearer " + token);
        }));
    beast::websocket::response_type response;
    beast::error_code ec;
    ws.handshake(response, "127.0.0.1", path, ec);
    if (ec) return "refused";
    ws.write(net::buffer(std::string("ping")));
    beast::flat_buffer buffer;
    ws.read(buffer);
    return beast::buffers_to_string(buffer.data());
  }

  Router router_{"t"};
  MetricsRegistry metrics_;
  std::ostringstream log_text_;
  JsonLog log_{log_text_};
  std::shared_ptr<StreamHub> hub_ = std::make_shared<StreamHub>(StreamHubOptions{});
  std::optional<HttpServer> server_;
  std::thread thread_;
  unsigned short port_ = 0;
  std::atomic<int> echoed_{0};
  std::string stop_reason_;
};

TEST_F(HttpServerTest, ExtraWebsocketEndpointsGetTheUpgradedConnectionBehindTheToken) {
  start();
  EXPECT_EQ(echo("/api/v1/echo", ""), "refused");
  EXPECT_EQ(upgrade_status("/api/v1/echo", ""), 401u);
  EXPECT_EQ(upgrade_status("/api/v1/echo", "Authorization: Bearer wrong\r\n"), 401u);
  EXPECT_EQ(upgrade_status("/api/v1/other", "Authorization: Bearer t\r\n"), 404u);
  EXPECT_EQ(echoed_, 0);
  EXPECT_EQ(echo("/api/v1/echo", "t"), "ping");  // Only the handler echoes.
  EXPECT_THROW(server_->add_websocket_endpoint("/api/v1/echo", RouteAccess::kRead, {}),
               std::invalid_argument);
  EXPECT_THROW(server_->add_websocket_endpoint("/api/v1/stream", RouteAccess::kRead, {}),
               std::invalid_argument);
}

TEST_F(HttpServerTest, StopRunsTheShutdownHookAndReturnsFromRun) {
  start();
  testing::ApiClient client(port_);
  EXPECT_EQ(client.get("/nothing").status, 404u);
  server_->stop();
  thread_.join();
  EXPECT_EQ(stop_reason_, "stop()");
  EXPECT_NE(log_text_.str().find("\"msg\":\"shutting down\""), std::string::npos);
}

TEST_F(HttpServerTest, ANextServerTakesOverTheSocketWithoutRefusingAConnection) {
  start();
  const int listener = server_->duplicate_listener();
  server_->stop();
  thread_.join();
  server_.reset();
  // Between the two servers a client connects and sends its request: the kernel queues it on the
  // socket that the next server adopts, so it is answered, not refused.
  net::io_context ioc;
  tcp::socket early(ioc);
  early.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), port_));
  const std::string request =
      "GET /nothing HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n";
  net::write(early, net::buffer(request));
  Router next_router{"t"};
  HttpServer next(HttpServerOptions{.port = 0}, next_router, metrics_, hub_, log_);
  EXPECT_EQ(next.adopt(listener), port_);
  std::thread serving([&next] { next.run([](std::string_view) {}); });
  beast::flat_buffer buffer;
  beast::http::response<beast::http::string_body> response;
  beast::error_code ec;
  beast::http::read(early, buffer, response, ec);
  EXPECT_FALSE(ec) << ec.message();
  EXPECT_EQ(response.result_int(), 404u);
  EXPECT_EQ(testing::ApiClient(port_).get("/nothing").status, 404u);
  next.stop();
  serving.join();
}

TEST_F(HttpServerTest, DuplicatingBeforeListeningIsALogicError) {
  server_.emplace(HttpServerOptions{.port = 0}, router_, metrics_, hub_, log_);
  EXPECT_THROW(server_->duplicate_listener(), std::logic_error);
  server_.reset();
}

}  // namespace
}  // namespace vlpg::server::http
