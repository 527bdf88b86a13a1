#ifndef VLPG_TESTS_API_API_CLIENT_H_
#define VLPG_TESTS_API_API_CLIENT_H_

// Synchronous HTTP and WebSocket clients for the black-box API tests. Beast stays in
// api_client.cc (compiled once into vlpg_api_test_client): instantiating its HTTP and WebSocket
// templates in every test file cost ~25 s of compile time each.

#include <boost/beast/http/verb.hpp>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace vlpg::testing {

namespace bhttp = boost::beast::http;

struct ApiResponse {
  unsigned status = 0;
  std::string body;
  std::map<std::string, std::string> headers;  // Lower-case names.

  nlohmann::json json() const;
  // error.code of a JSON error body, or "" when it has none.
  std::string error_code() const;
  std::string error_field() const;
};

// One keep-alive HTTP/1.1 connection to 127.0.0.1:'port', reopened when the server closed it.
class ApiClient {
 public:
  explicit ApiClient(unsigned short port, std::string token = "");
  ~ApiClient();
  ApiClient(const ApiClient&) = delete;
  ApiClient& operator=(const ApiClient&) = delete;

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

  // Reconnects once when the server had closed the connection (Connection: close, timeout).
  ApiResponse request(bhttp::verb method, const std::string& target, const std::string& body,
                      const std::map<std::string, std::string>& headers = {});

  // The request written verbatim ('raw' holds the request line, headers and body) on a new
  // connection; returns the parsed response.
  ApiResponse raw(const std::string& raw_request);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Polls GET /api/v1/missions/{id} until its state is 'state' or 'timeout' passes; returns the
// last JSON seen.
nlohmann::json wait_for_mission(ApiClient& client, std::int64_t id, const std::string& state,
                                std::chrono::seconds timeout = std::chrono::seconds(60));

// A dashboard stream client on 127.0.0.1:'port' /api/v1/stream.
class StreamClient {
 public:
  // 'receive_buffer_bytes' > 0 shrinks the socket's receive buffer (a slow client's).
  // 'path': another WebSocket endpoint of the service (the robot link), 'token' its bearer.
  explicit StreamClient(unsigned short port, int receive_buffer_bytes = 0,
                        const std::string& path = "/api/v1/stream", const std::string& token = "");
  ~StreamClient();
  StreamClient(const StreamClient&) = delete;
  StreamClient& operator=(const StreamClient&) = delete;

  void send(const nlohmann::json& message) { send_text(message.dump()); }
  void send_text(const std::string& text);
  void send_binary(const std::string& data);

  // Subscribes to 'topics' and waits for the acknowledgement.
  nlohmann::json subscribe(const std::vector<std::string>& topics);

  // The next message, or nullopt after 'timeout' (the client is then unusable) or when the
  // server closed the stream (close_code() says why).
  std::optional<nlohmann::json> read(std::chrono::milliseconds timeout);

  // Reads until a message on 'topic' arrives or 'timeout' passes.
  std::optional<nlohmann::json> read_topic(const std::string& topic,
                                           std::chrono::milliseconds timeout);

  std::optional<std::uint16_t> close_code() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vlpg::testing

#endif  // VLPG_TESTS_API_API_CLIENT_H_
