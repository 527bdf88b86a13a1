// What a hostile web page or a fuzzer sends to `vlpg-nav serve` (issue 14), as raw requests
// against the real executable: cross-site and DNS-rebinding requests and WebSocket upgrades,
// bytes that are not UTF-8, implausible maps, and the README's promises on errors.

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/time.h>

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/write.hpp>
#include <fstream>
#include <sstream>

#include "tests/api/api_client.h"
#include "tests/api/server_process.h"

namespace vlpg::testing {
namespace {

namespace net = boost::asio;
using tcp = net::ip::tcp;

using nlohmann::json;

// Writes 'request' on a new connection and returns all the server sends until it closes
// (or 5 s pass): status line, headers and body as bytes.
std::string exchange(unsigned short port, const std::string& request) {
  net::io_context ioc;
  tcp::socket socket(ioc);
  socket.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), port));
  timeval timeout{5, 0};
  setsockopt(socket.native_handle(), SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
  net::write(socket, net::buffer(request));
  std::string out;
  char buf[4096];
  boost::system::error_code ec;
  while (!ec) out.append(buf, socket.read_some(net::buffer(buf), ec));
  return out;
}

// A raw request of 'method' 'target' with 'headers' (each ending in \r\n) and 'body'.
std::string request(const std::string& method, const std::string& target,
                    const std::string& headers, const std::string& body = "") {
  return method + " " + target + " HTTP/1.1\r\n" + headers +
         "Content-Length: " + std::to_string(body.size()) + "\r\nConnection: close\r\n\r\n" + body;
}

// A WebSocket upgrade of 'path' with 'headers' (Host, Origin, ...).
std::string upgrade(const std::string& path, const std::string& headers,
                    const std::string& key = "dGhlIHNhbXBsZSBub25jZQ==") {
  return "GET " + path + " HTTP/1.1\r\n" + headers +
         "Connection: Upgrade\r\nUpgrade: websocket\r\nSec-WebSocket-Version: 13\r\n"
         "Sec-WebSocket-Key: " +
         key + "\r\n\r\n";
}

// The sum of every vlpg_http_requests_total sample.
double requests_counted(ApiClient& client) {
  std::istringstream lines(client.get("/metrics").body);
  double total = 0.0;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("vlpg_http_requests_total{", 0) == 0) {
      total += std::stod(line.substr(line.rfind(' ') + 1));
    }
  }
  return total;
}

class HttpHardeningTest : public ::testing::Test {
 protected:
  void SetUp() override { seed_default_graph(db()); }
  std::filesystem::path db() const { return dir_.path() / "graph.sqlite"; }
  ServerProcess::Config config(std::vector<std::string> args = {}) const {
    return {db(), {}, std::move(args), {}};
  }

  TempDir dir_;
};

TEST_F(HttpHardeningTest, ACrossSitePageCannotStartAMissionOrChangeTheGraph) {
  ServerProcess server(config());
  ApiClient client(server.port());
  const std::string port = std::to_string(server.port());
  const std::string own = "Host: 127.0.0.1:" + port + "\r\n";
  const std::string mission = R"({"text": "view the stove"})";
  // The issue's request: a page at evil.example re-pointed at 127.0.0.1 (DNS rebinding).
  ApiResponse r =
      client.raw(request("POST", "/api/v1/missions",
                         "Host: evil.example:" + port + "\r\nOrigin: http://evil.example:" + port +
                             "\r\nContent-Type: text/plain\r\n",
                         mission));
  EXPECT_EQ(r.status, 403u) << r.body;
  EXPECT_EQ(r.error_code(), "forbidden_host");
  // A page on another site posting to the service by its own address.
  r = client.raw(request("POST", "/api/v1/missions",
                         own + "Origin: http://evil.example\r\nContent-Type: text/plain\r\n",
                         mission));
  EXPECT_EQ(r.status, 403u) << r.body;
  EXPECT_EQ(r.error_code(), "forbidden_origin");
  r = client.raw(request("DELETE", "/api/v1/graph/nodes/1", own + "Origin: null\r\n"));
  EXPECT_EQ(r.error_code(), "forbidden_origin");
  // Without an Origin (curl, a robot) a JSON body must still say it is JSON.
  r = client.raw(
      request("POST", "/api/v1/missions", own + "Content-Type: text/plain\r\n", mission));
  EXPECT_EQ(r.status, 415u) << r.body;
  EXPECT_EQ(r.error_code(), "unsupported_media_type");
  EXPECT_TRUE(client.get("/api/v1/missions").json()["missions"].empty());
  EXPECT_EQ(client.get("/api/v1/graph/nodes/1").status, 200u);
  // Reading by a foreign name is refused too (rebinding reads the map and the camera).
  EXPECT_EQ(client.raw(request("GET", "/api/v1/map", "Host: evil.example\r\n")).status, 403u);
  EXPECT_EQ(client.raw(request("GET", "/", "Host: evil.example:" + port + "\r\n")).status, 403u);

  // The service's own page, tools and other loopback names keep working.
  const std::string query = R"({"object": "stove"})";
  for (const std::string& headers :
       {own + "Origin: http://127.0.0.1:" + port + "\r\n", own,
        "Host: localhost:" + port + "\r\nOrigin: http://localhost:" + port + "\r\n",
        std::string("Host: [::1]:") + port + "\r\n", std::string()}) {
    r = client.raw(request("POST", "/api/v1/viewpoints",
                           headers + "Content-Type: application/json; charset=utf-8\r\n", query));
    EXPECT_EQ(r.status, 200u) << headers << r.body;
  }
  // A cross-site GET (an <img>, a link) changes nothing and its answer stays unreadable to the
  // page (no CORS headers): allowed.
  EXPECT_EQ(client.raw(request("GET", "/healthz", own + "Origin: http://evil.example\r\n")).status,
            200u);
  EXPECT_NE(
      client.get("/metrics")
          .body.find(R"(vlpg_http_requests_total{route="refused",method="POST",status="403"} 2)"),
      std::string::npos);
}

TEST_F(HttpHardeningTest, EveryWebSocketUpgradeObeysTheOriginRule) {
  ServerProcess server(config({"--robot", "remote"}));
  ApiClient client(server.port());
  const std::string port = std::to_string(server.port());
  const std::string own = "Host: 127.0.0.1:" + port + "\r\n";
  for (const char* path : {"/api/v1/stream", "/api/v1/foxglove", "/api/v1/robot"}) {
    const ApiResponse foreign = client.raw(upgrade(path, own + "Origin: http://evil.example\r\n"));
    EXPECT_EQ(foreign.status, 403u) << path << foreign.body;
    EXPECT_EQ(foreign.error_code(), "forbidden_origin") << path;
    EXPECT_EQ(client.raw(upgrade(path, "Host: evil.example:" + port + "\r\n")).status, 403u);
    // An empty or short key is no RFC 6455 handshake.
    const ApiResponse keyless = client.raw(upgrade(path, own, ""));
    EXPECT_EQ(keyless.status, 400u) << path << keyless.body;
    EXPECT_EQ(client.raw(upgrade(path, own, "c2hvcnQ=")).status, 400u) << path;
  }
  std::string extra = "Sec-WebSocket-Protocol: foxglove.websocket.v1\r\n";
  for (const char* path : {"/api/v1/stream", "/api/v1/foxglove"}) {
    EXPECT_EQ(
        client.raw(upgrade(path, own + "Origin: http://127.0.0.1:" + port + "\r\n" + extra)).status,
        101u)
        << path;
    EXPECT_EQ(client.raw(upgrade(path, own + extra)).status, 101u) << path;  // No Origin.
  }
  StreamClient stream(server.port());  // Beast's client sends no Origin.
  EXPECT_EQ(stream.subscribe({"pose"})["type"], "subscribed");
}

TEST_F(HttpHardeningTest, AllowedHostsAndOriginsAreSettingsAndBadOnesExitTwo) {
  const std::filesystem::path file = dir_.path() / "config.json";
  std::ofstream(file) << R"({"allowed_origins": ["https://app.foxglove.dev"]})";
  ServerProcess server(
      config({"--config", file.string(), "--allowed-hosts", "Robot.Local,nav.lan"}));
  ApiClient client(server.port());
  const std::string port = std::to_string(server.port());
  EXPECT_EQ(client.raw(request("GET", "/healthz", "Host: robot.local:" + port + "\r\n")).status,
            200u);
  EXPECT_EQ(client.raw(request("GET", "/healthz", "Host: nav.lan\r\n")).status, 200u);
  EXPECT_EQ(client.raw(request("GET", "/healthz", "Host: other.lan\r\n")).status, 403u);
  const std::string own = "Host: 127.0.0.1:" + port + "\r\n";
  const std::string foxglove = "Sec-WebSocket-Protocol: foxglove.websocket.v1\r\n";
  EXPECT_EQ(
      client
          .raw(upgrade("/api/v1/foxglove", own + "Origin: https://app.foxglove.dev\r\n" + foxglove))
          .status,
      101u);
  EXPECT_EQ(client.raw(upgrade("/api/v1/foxglove", own + "Origin: https://evil.dev\r\n" + foxglove))
                .status,
            403u);

  for (const auto& [args, env, needle] : std::vector<
           std::tuple<std::vector<std::string>, std::map<std::string, std::string>, std::string>>{
           {{"--allowed-hosts", "robot.local:8080"}, {}, "allowed_hosts"},
           {{}, {{"VLPG_ALLOWED_ORIGINS", "app.foxglove.dev"}}, "allowed_origins"},
           {{}, {{"VLPG_TOKEN", "   "}}, "token: is only whitespace"},
           {{"--token", "\t"}, {}, "token: is only whitespace"},
           {{"--token", " abc"}, {}, "token: starts or ends with whitespace"}}) {
    ServerProcess refused({db(), {}, args, env}, ServerProcess::NoWait{});
    EXPECT_EQ(refused.wait_exit(), 2) << needle;
    EXPECT_NE(refused.log_text().find(needle), std::string::npos) << refused.log_text();
  }
}

TEST_F(HttpHardeningTest, EveryByteSequenceGetsAWellFormedAnswerAndIsCounted) {
  ServerProcess server(config());
  ApiClient client(server.port());
  const double before = requests_counted(client);
  const std::string host = "Host: 127.0.0.1\r\n";
  const std::vector<std::pair<std::string, std::string>> requests = {
      {"GET", "/api/v1/missions/%ff"},
      {"GET", "/api/v1/missions/%c3%28"},
      {"GET", "/api/v1/missions/%ed%a0%80"},
      {"GET", "/api/v1/missions/%ff/events"},
      {"POST", "/api/v1/missions/%ff/cancel"},
      {"DELETE", "/api/v1/graph/nodes/%ff"},
      {"GET", "/api/v1/missions?state=%ff"},
      {"GET", "/api/v1/graph/nodes?limit=%ff"},
      {"GET", "/api/v1/missions/\xff"},
      {"GET", "/api/v1/\xc3\x28"},
      {"GET", "/\xff"},
      {"GET", "/%ff"},
      {"GET", "/js/\xed\xa0\x80.js"},
  };
  for (const auto& [method, target] : requests) {
    const ApiResponse r = client.raw(request(method, target, host));
    EXPECT_GE(r.status, 400u) << target;
    EXPECT_LT(r.status, 500u) << target;
    const json body = json::parse(r.body, nullptr, false);
    ASSERT_FALSE(body.is_discarded()) << target << ": " << r.body;
    const std::string code = body["error"]["code"].get<std::string>();
    EXPECT_NE(code, "invalid_json") << target;
    EXPECT_EQ(r.body.find("json.exception"), std::string::npos) << target << ": " << r.body;
    EXPECT_EQ(r.body.find('\xff'), std::string::npos) << target;  // Replaced, not echoed.
  }
  // Each of them, and the first /metrics, is in the request counter.
  EXPECT_EQ(requests_counted(client) - before, static_cast<double>(requests.size() + 1));
  EXPECT_EQ(server.log_text().find("I/O handler threw"), std::string::npos) << server.log_text();
}

TEST_F(HttpHardeningTest, ImplausibleMapsAre422InvalidMapNamingFieldAndRange) {
  ServerProcess server(config());
  ApiClient client(server.port());
  const json good = {{"width", 2},
                     {"height", 2},
                     {"resolution", 0.1},
                     {"origin", {{"x", -1.0}, {"y", -2.0}, {"theta", 0.0}}},
                     {"data", "AGT/AA=="}};
  const auto with = [&good](const std::string& key, const json& value) {
    json m = good;
    if (key.rfind("origin.", 0) == 0) {
      m["origin"][key.substr(7)] = value;
    } else {
      m[key] = value;
    }
    return m;
  };
  json strip = with("width", 20000);
  strip["height"] = 1;
  strip["data"] = std::string(20000 / 3 * 4, 'A') + "AA==";  // 20000 zero bytes.
  for (const auto& [map, field] :
       std::vector<std::pair<json, std::string>>{{with("resolution", 1e-300), "resolution"},
                                                 {with("resolution", 1e300), "resolution"},
                                                 {with("resolution", 5e-324), "resolution"},
                                                 {with("resolution", -0.1), "resolution"},
                                                 {with("origin.x", 1e300), "origin.x"},
                                                 {with("origin.theta", 1e10), "origin.theta"},
                                                 {strip, "height"}}) {
    const ApiResponse r = client.put("/api/v1/map", map);
    EXPECT_EQ(r.status, 422u) << field << r.body;
    EXPECT_EQ(r.error_code(), "invalid_map") << r.body;
    EXPECT_EQ(r.error_field(), field) << r.body;
    EXPECT_NE(r.json()["error"]["message"].get<std::string>().find("accepted"), std::string::npos)
        << r.body;
  }
  EXPECT_EQ(client.get("/api/v1/map").json()["width"], 264);  // Nothing changed.
  EXPECT_EQ(client.put("/api/v1/map", good).status, 200u);
}

TEST_F(HttpHardeningTest, ErrorsAreAsTheReadmeSays) {
  ServerProcess server(config());
  ApiClient client(server.port());
  // A number beyond a double is non-finite, like one beyond float32; NaN is not JSON.
  ApiResponse r =
      client.post("/api/v1/viewpoints", std::string(R"({"object": "stove", "k": 1e999})"));
  EXPECT_EQ(r.status, 422u) << r.body;
  EXPECT_EQ(r.error_code(), "non_finite");
  r = client.post("/api/v1/viewpoints", std::string(R"({"object": "stove", "k": NaN})"));
  EXPECT_EQ(r.status, 400u) << r.body;
  EXPECT_EQ(r.error_code(), "malformed_json");
  // Messages and fields keep what follows a NUL byte.
  r = client.post("/api/v1/viewpoints", std::string(R"({"object": "stove", "a\u0000b": 1})"));
  EXPECT_EQ(r.error_code(), "unknown_field");
  EXPECT_EQ(r.json()["error"]["message"], std::string("unknown field 'a\0b'", 19));
  EXPECT_EQ(r.error_field(), std::string("a\0b", 3));
  // Length limits count bytes: 101 two-byte characters are 202 bytes, over 200.
  std::string wide;
  for (int i = 0; i < 101; ++i) wide += "\xc3\xa9";
  r = client.post("/api/v1/viewpoints", json{{"object", wide}});
  EXPECT_EQ(r.status, 422u) << r.body;
  EXPECT_NE(r.body.find("bytes"), std::string::npos) << r.body;
  // Headers over the limit: 431.
  r = client.raw(
      request("GET", "/healthz", "Host: 127.0.0.1\r\nX-Pad: " + std::string(20000, 'a') + "\r\n"));
  EXPECT_EQ(r.status, 431u);
  EXPECT_EQ(r.error_code(), "headers_too_large");
  // An HTTP/1.0 request gets an HTTP/1.0 answer (and the connection closes after it).
  const std::string answer = exchange(server.port(), "GET /healthz HTTP/1.0\r\n\r\n");
  EXPECT_EQ(answer.rfind("HTTP/1.0 200 OK\r\n", 0), 0u) << answer;
  EXPECT_NE(answer.find(R"({"status":"ok"})"), std::string::npos) << answer;
}

}  // namespace
}  // namespace vlpg::testing
