#include "tests/api/api_client.h"

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <cctype>
#include <thread>

namespace vlpg::testing {
namespace {

namespace beast = boost::beast;
namespace net = boost::asio;
using tcp = net::ip::tcp;

nlohmann::json parse_or_discarded(const std::string& body) {
  return nlohmann::json::parse(body, nullptr, false);
}

ApiResponse convert(const bhttp::response<bhttp::string_body>& res) {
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

}  // namespace

nlohmann::json ApiResponse::json() const {
  nlohmann::json j = parse_or_discarded(body);
  if (j.is_discarded()) throw std::runtime_error("response is not JSON: " + body);
  return j;
}

std::string ApiResponse::error_code() const {
  const nlohmann::json j = parse_or_discarded(body);
  if (j.is_discarded() || !j.contains("error")) return "";
  return j["error"].value("code", "");
}

std::string ApiResponse::error_field() const {
  const nlohmann::json j = parse_or_discarded(body);
  if (j.is_discarded() || !j.contains("error")) return "";
  return j["error"].value("field", "");
}

struct ApiClient::Impl {
  ApiResponse exchange(bhttp::verb method, const std::string& target, const std::string& body,
                       const std::map<std::string, std::string>& headers) {
    if (!stream) {
      stream.emplace(ioc);
      stream->connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), port));
    }
    bhttp::request<bhttp::string_body> req(method, target, 11);
    req.set(bhttp::field::host, "127.0.0.1");
    if (!body.empty()) req.set(bhttp::field::content_type, "application/json");
    if (!token.empty()) req.set(bhttp::field::authorization, "Bearer " + token);
    for (const auto& [k, v] : headers) req.set(k, v);
    req.body() = body;
    req.prepare_payload();
    bhttp::write(*stream, req);
    bhttp::response_parser<bhttp::string_body> parser;
    parser.body_limit(64u << 20);
    bhttp::read(*stream, buffer, parser);
    const auto res = parser.release();
    ApiResponse out = convert(res);
    if (!res.keep_alive()) stream.reset();
    return out;
  }

  net::io_context ioc;
  unsigned short port = 0;
  std::string token;
  std::optional<beast::tcp_stream> stream;
  beast::flat_buffer buffer;
};

ApiClient::ApiClient(unsigned short port, std::string token) : impl_(std::make_unique<Impl>()) {
  impl_->port = port;
  impl_->token = std::move(token);
}

ApiClient::~ApiClient() = default;

ApiResponse ApiClient::request(bhttp::verb method, const std::string& target,
                               const std::string& body,
                               const std::map<std::string, std::string>& headers) {
  for (int attempt = 0;; ++attempt) {
    try {
      return impl_->exchange(method, target, body, headers);
    } catch (const beast::system_error&) {
      impl_->stream.reset();  // Closed by the server (Connection: close, timeout): reconnect once.
      if (attempt > 0) throw;
    }
  }
}

ApiResponse ApiClient::raw(const std::string& raw_request) {
  beast::tcp_stream stream(impl_->ioc);
  stream.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), impl_->port));
  net::write(stream, net::buffer(raw_request));
  beast::flat_buffer buffer;
  bhttp::response<bhttp::string_body> res;
  bhttp::read(stream, buffer, res);
  return convert(res);
}

nlohmann::json wait_for_mission(ApiClient& client, std::int64_t id, const std::string& state,
                                std::chrono::seconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  nlohmann::json m;
  while (std::chrono::steady_clock::now() < deadline) {
    m = client.get("/api/v1/missions/" + std::to_string(id)).json();
    if (m["state"] == state) return m;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return m;
}

struct StreamClient::Impl {
  net::io_context ioc;
  beast::websocket::stream<beast::tcp_stream> ws{ioc};
  std::optional<std::uint16_t> close_code;
};

StreamClient::StreamClient(unsigned short port, int receive_buffer_bytes, const std::string& path,
                           const std::string& token)
    : impl_(std::make_unique<Impl>()) {
  auto& ws = impl_->ws;
  auto& socket = beast::get_lowest_layer(ws).socket();
  socket.open(tcp::v4());
  if (receive_buffer_bytes > 0) {
    socket.set_option(net::socket_base::receive_buffer_size(receive_buffer_bytes));
  }
  beast::get_lowest_layer(ws).connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), port));
  if (!token.empty()) {
    ws.set_option(
        beast::websocket::stream_base::decorator([token](beast::websocket::request_type& req) {
          req.set(bhttp::field::authorization, "Bearer " + token);
        }));
  }
  ws.handshake("127.0.0.1", path);
}

StreamClient::~StreamClient() = default;

void StreamClient::send_text(const std::string& text) {
  impl_->ws.text(true);
  impl_->ws.write(net::buffer(text));
}

void StreamClient::send_binary(const std::string& data) {
  impl_->ws.binary(true);
  impl_->ws.write(net::buffer(data));
}

nlohmann::json StreamClient::subscribe(const std::vector<std::string>& topics) {
  send({{"subscribe", topics}});
  return read(std::chrono::seconds(5)).value_or(nlohmann::json());
}

std::optional<nlohmann::json> StreamClient::read(std::chrono::milliseconds timeout) {
  auto& ws = impl_->ws;
  auto& ioc = impl_->ioc;
  beast::flat_buffer buffer;
  std::optional<beast::error_code> result;
  ws.async_read(buffer, [&](beast::error_code ec, std::size_t) { result = ec; });
  ioc.restart();
  ioc.run_for(timeout);
  if (!result) {
    beast::get_lowest_layer(ws).socket().close();
    ioc.restart();
    ioc.run();
    return std::nullopt;
  }
  if (*result) {
    if (*result == beast::websocket::error::closed) impl_->close_code = ws.reason().code;
    return std::nullopt;
  }
  return nlohmann::json::parse(beast::buffers_to_string(buffer.data()));
}

std::optional<nlohmann::json> StreamClient::read_topic(const std::string& topic,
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

std::optional<std::uint16_t> StreamClient::close_code() const { return impl_->close_code; }

}  // namespace vlpg::testing
