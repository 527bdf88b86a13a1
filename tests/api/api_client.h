#ifndef VLPG_TESTS_API_API_CLIENT_H_
#define VLPG_TESTS_API_API_CLIENT_H_

// Synchronous Beast HTTP and WebSocket clients for the black-box API tests.

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

namespace vlpg::testing {

namespace beast = boost::beast;
namespace bhttp = beast::http;
namespace net = boost::asio;
using tcp = net::ip::tcp;

struct ApiResponse {
  unsigned status = 0;
  std::string body;
  std::map<std::string, std::string> headers;  // Lower-case names.

  nlohmann::json json() const {
    nlohmann::json j = nlohmann::json::parse(body, nullptr, false);
    if (j.is_discarded()) throw std::runtime_error("response is not JSON: " + body);
    return j;
  }
  // error.code of a JSON error body, or "" when it has none.
  std::string error_code() const {
    const nlohmann::json j = nlohmann::json::parse(body, nullptr, false);
    if (j.is_discarded() || !j.contains("error")) return "";
    return j["error"].value("code", "");
  }
  std::string error_field() const {
    const nlohmann::json j = nlohmann::json::parse(body, nullptr, false);
    if (j.is_discarded() || !j.contains("error")) return "";
    return j["error"].value("field", "");
  }
};

// One keep-alive HTTP/1.1 connection to 127.0.0.1:'port', reopened when the server closed it.
class ApiClient {
 public:
  explicit ApiClient(unsigned short port, std::string token = "")
      : port_(port), token_(std::move(token)) {}

  ApiResponse get(const std::string& target) { return request(bhttp::verb::get, target, ""); }
  ApiResponse post(const std::string& target, const std::string& body) {
    return request(bhttp::verb::post, target, body);
  }
  ApiResponse post(const std::string& target, const nlohmann::json& body) {
    return post(target, body.dump());
  }
  ApiResponse put(const std::string& target, const nlohmann::json& body) {
    return request(bhttp::verb::put, target, body.dump());
  }
  ApiResponse del(const std::string& target) { return request(bhttp::verb::delete_, target, ""); }

  ApiResponse request(bhttp::verb method, const std::string& target, const std::string& body,
                      const std::map<std::string, std::string>& headers = {}) {
    for (int attempt = 0;; ++attempt) {
      try {
        return exchange(method, target, body, headers);
      } catch (const beast::system_error&) {
        stream_.reset();  // Closed by the server (Connection: close, timeout): reconnect once.
        if (attempt > 0) throw;
      }
    }
  }

  // The request written verbatim ('raw' holds the request line, headers and body) on a new
  // connection; returns the parsed response.
  ApiResponse raw(const std::string& raw_request) {
    beast::tcp_stream stream(ioc_);
    stream.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), port_));
    net::write(stream, net::buffer(raw_request));
    beast::flat_buffer buffer;
    bhttp::response<bhttp::string_body> res;
    bhttp::read(stream, buffer, res);
    return convert(res);
  }

 private:
  ApiResponse exchange(bhttp::verb method, const std::string& target, const std::string& body,
                       const std::map<std::string, std::string>& headers) {
    if (!stream_) {
      stream_.emplace(ioc_);
      stream_->connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), port_));
    }
    bhttp::request<bhttp::string_body> req(method, target, 11);
    req.set(bhttp::field::host, "127.0.0.1");
    if (!body.empty()) req.set(bhttp::field::content_type, "application/json");
    if (!token_.empty()) req.set(bhttp::field::authorization, "Bearer " + token_);
    for (const auto& [k, v] : headers) req.set(k, v);
    req.body() = body;
    req.prepare_payload();
    bhttp::write(*stream_, req);
    bhttp::response_parser<bhttp::string_body> parser;
    parser.body_limit(64u << 20);
    bhttp::read(*stream_, buffer_, parser);
    const auto res = parser.release();
    ApiResponse out = convert(res);
    if (!res.keep_alive()) stream_.reset();
    return out;
  }

  static ApiResponse convert(const bhttp::response<bhttp::string_body>& res) {
    ApiResponse out;
    out.status = res.result_int();
    out.body = res.body();
    for (const auto& field : res) {
      std::string name(field.name_string());
      for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      out.headers[name] = std::string(field.value());
    }
    return out;
  }

  net::io_context ioc_;
  unsigned short port_;
  std::string token_;
  std::optional<beast::tcp_stream> stream_;
  beast::flat_buffer buffer_;
};

// Polls GET /api/v1/missions/{id} until its state is 'state' or 'timeout' passes; returns the
// last JSON seen.
inline nlohmann::json wait_for_mission(ApiClient& client, std::int64_t id, const std::string& state,
                                       std::chrono::seconds timeout = std::chrono::seconds(60)) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  nlohmann::json m;
  while (std::chrono::steady_clock::now() < deadline) {
    m = client.get("/api/v1/missions/" + std::to_string(id)).json();
    if (m["state"] == state) return m;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return m;
}

// A dashboard stream client on 127.0.0.1:'port' /api/v1/stream.
class StreamClient {
 public:
  // 'receive_buffer_bytes' > 0 shrinks the socket's receive buffer (a slow client's).
  // 'path': another WebSocket endpoint of the service (the robot link), 'token' its bearer.
  explicit StreamClient(unsigned short port, int receive_buffer_bytes = 0,
                        const std::string& path = "/api/v1/stream", const std::string& token = "")
      : ws_(ioc_) {
    auto& socket = beast::get_lowest_layer(ws_).socket();
    socket.open(tcp::v4());
    if (receive_buffer_bytes > 0) {
      socket.set_option(net::socket_base::receive_buffer_size(receive_buffer_bytes));
    }
    beast::get_lowest_layer(ws_).connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), port));
    if (!token.empty()) {
      ws_.set_option(
          beast::websocket::stream_base::decorator([token](beast::websocket::request_type& req) {
            req.set(bhttp::field::authorization, "Bearer " + token);
          }));
    }
    ws_.handshake("127.0.0.1", path);
  }

  void send(const nlohmann::json& message) { send_text(message.dump()); }
  void send_text(const std::string& text) {
    ws_.text(true);
    ws_.write(net::buffer(text));
  }
  void send_binary(const std::string& data) {
    ws_.binary(true);
    ws_.write(net::buffer(data));
  }

  // Subscribes to 'topics' and waits for the acknowledgement.
  nlohmann::json subscribe(const std::vector<std::string>& topics) {
    send({{"subscribe", topics}});
    return read(std::chrono::seconds(5)).value_or(nlohmann::json());
  }

  // The next message, or nullopt after 'timeout' (the client is then unusable) or when the
  // server closed the stream (close_code() says why).
  std::optional<nlohmann::json> read(std::chrono::milliseconds timeout) {
    beast::flat_buffer buffer;
    std::optional<beast::error_code> result;
    ws_.async_read(buffer, [&](beast::error_code ec, std::size_t) { result = ec; });
    ioc_.restart();
    ioc_.run_for(timeout);
    if (!result) {
      beast::get_lowest_layer(ws_).socket().close();
      ioc_.restart();
      ioc_.run();
      return std::nullopt;
    }
    if (*result) {
      if (*result == beast::websocket::error::closed) close_code_ = ws_.reason().code;
      return std::nullopt;
    }
    return nlohmann::json::parse(beast::buffers_to_string(buffer.data()));
  }

  // Reads until a message on 'topic' arrives or 'timeout' passes.
  std::optional<nlohmann::json> read_topic(const std::string& topic,
                                           std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          deadline - std::chrono::steady_clock::now());
      auto m = read(left);
      if (!m) return std::nullopt;
      if (m->value("topic", "") == topic) return m;
    }
    return std::nullopt;
  }

  std::optional<std::uint16_t> close_code() const { return close_code_; }

 private:
  net::io_context ioc_;
  beast::websocket::stream<beast::tcp_stream> ws_;
  std::optional<std::uint16_t> close_code_;
};

}  // namespace vlpg::testing

#endif  // VLPG_TESTS_API_API_CLIENT_H_
