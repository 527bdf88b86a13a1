// `vlpg-nav serve` as users start it: configuration, health, metrics, auth, static files and
// a clean shutdown, against the real executable.

#include <gtest/gtest.h>

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/write.hpp>
#include <boost/beast/core/flat_buffer.hpp>
#include <boost/beast/core/tcp_stream.hpp>
#include <boost/beast/http.hpp>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include "tests/api/api_client.h"
#include "tests/api/server_process.h"

namespace vlpg::testing {
namespace {

namespace beast = boost::beast;
namespace net = boost::asio;
using tcp = net::ip::tcp;

class ServeBasicsTest : public ::testing::Test {
 protected:
  void SetUp() override { seed_default_graph(db()); }
  std::filesystem::path db() const { return dir_.path() / "graph.sqlite"; }

  TempDir dir_;
};

TEST_F(ServeBasicsTest, HealthzAnswersAndSigtermExitsCleanlyAfterACheckpoint) {
  ServerProcess server({db(), {}, {}, {}});
  ApiClient client(server.port());
  const ApiResponse r = client.get("/healthz");
  EXPECT_EQ(r.status, 200u);
  EXPECT_EQ(r.json()["status"], "ok");
  EXPECT_EQ(r.headers.at("content-type"), "application/json");
  EXPECT_EQ(server.terminate(), 0) << server.log_text();
  const auto stopped = server.log_lines("stopped");
  ASSERT_EQ(stopped.size(), 1u) << server.log_text();
  EXPECT_TRUE(stopped[0]["checkpointed"].get<bool>());
  // wal_checkpoint(TRUNCATE) and the close leave no WAL content behind.
  const std::filesystem::path wal = db().string() + "-wal";
  EXPECT_TRUE(!std::filesystem::exists(wal) || std::filesystem::file_size(wal) == 0);
}

TEST_F(ServeBasicsTest, LogsAreJsonLinesAndNameTheEphemeralPort) {
  ServerProcess server({db(), {}, {}, {}});
  const auto listening = server.log_lines("listening");
  ASSERT_EQ(listening.size(), 1u);
  EXPECT_GT(listening[0]["port"].get<int>(), 0);
  EXPECT_EQ(listening[0]["level"], "info");
  EXPECT_TRUE(listening[0]["ts"].is_string());
  EXPECT_EQ(server.log_lines("starting").at(0)["sqlite"], "3.40.1");
}

TEST_F(ServeBasicsTest, MetricsArePrometheusTextWithRequestsGraphAndStreamSeries) {
  ServerProcess server({db(), {}, {}, {}});
  ApiClient client(server.port());
  for (int i = 0; i < 3; ++i) ASSERT_EQ(client.get("/healthz").status, 200u);
  ASSERT_EQ(client.get("/api/v1/nope").status, 404u);
  const ApiResponse r = client.get("/metrics");
  ASSERT_EQ(r.status, 200u);
  EXPECT_EQ(r.headers.at("content-type").rfind("text/plain; version=0.0.4", 0), 0u);
  const std::string& m = r.body;
  EXPECT_NE(m.find("# TYPE vlpg_http_requests_total counter"), std::string::npos);
  EXPECT_NE(m.find("vlpg_http_requests_total{route=\"/healthz\",method=\"GET\",status=\"200\"} 3"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("status=\"404\"} 1"), std::string::npos);
  EXPECT_NE(m.find("# TYPE vlpg_http_request_duration_seconds histogram"), std::string::npos);
  EXPECT_NE(m.find("vlpg_http_request_duration_seconds_bucket{route=\"/healthz\",le=\"+Inf\"} 3"),
            std::string::npos);
  EXPECT_NE(m.find("vlpg_http_request_duration_seconds_count{route=\"/healthz\"} 3"),
            std::string::npos);
  const auto graph = client.get("/api/v1/graph").json();
  EXPECT_NE(m.find("vlpg_graph_nodes " + std::to_string(graph["nodes"].get<int>())),
            std::string::npos);
  EXPECT_NE(m.find("vlpg_ws_clients 0"), std::string::npos);
  EXPECT_NE(m.find("vlpg_ws_dropped_messages_total{topic=\"pose\"} 0"), std::string::npos);
  // Every sample line is 'name{labels} value' or 'name value'.
  const std::regex sample(R"(^[a-zA-Z_:][a-zA-Z0-9_:]*(\{[^}]*\})? [-+0-9.eEInfNa]+$)");
  std::istringstream lines(m);
  for (std::string line; std::getline(lines, line);) {
    if (line.empty() || line[0] == '#') continue;
    EXPECT_TRUE(std::regex_match(line, sample)) << line;
  }
}

TEST_F(ServeBasicsTest, TokenGuardsMutatingEndpointsOnly) {
  ServerProcess server({db(), {}, {}, {{"VLPG_TOKEN", "s3cret"}}});
  ApiClient anonymous(server.port());
  ApiClient wrong(server.port(), "nope");
  ApiClient authorized(server.port(), "s3cret");
  const std::string target = "/api/v1/graph/nodes/1";
  const ApiResponse denied = anonymous.del(target);
  EXPECT_EQ(denied.status, 401u);
  EXPECT_EQ(denied.error_code(), "unauthorized");
  EXPECT_EQ(denied.headers.at("www-authenticate"), "Bearer");
  EXPECT_EQ(wrong.del(target).status, 401u);
  EXPECT_EQ(anonymous.put("/api/v1/graph/poses", {{"poses", nlohmann::json::array()}}).status,
            401u);
  EXPECT_EQ(anonymous.get(target).status, 200u);  // Reads stay open.
  EXPECT_EQ(anonymous.post("/api/v1/viewpoints", {{"object", "stove"}}).status, 200u);
  EXPECT_EQ(authorized.del(target).status, 200u);
  EXPECT_EQ(authorized.get(target).status, 404u);
}

TEST_F(ServeBasicsTest, RefusesToBindBeyondLoopbackWithoutAToken) {
  ServerProcess refused({db(), {}, {"--bind", "0.0.0.0"}, {}}, ServerProcess::NoWait{});
  EXPECT_EQ(refused.wait_exit(), 2);
  EXPECT_NE(refused.log_text().find("needs a token"), std::string::npos) << refused.log_text();
}

// The first start of a fresh file: the port is bound before the exploration, so a busy port
// fails at once (it took the whole exploration, 13.6 s, to say so).
TEST_F(ServeBasicsTest, ABusyPortFailsAtOnceBeforeAnyExploration) {
  ServerProcess holder({db(), {}, {}, {}});
  const auto start = std::chrono::steady_clock::now();
  ServerProcess refused(
      {dir_.path() / "fresh.sqlite", {}, {"--port", std::to_string(holder.port())}, {}},
      ServerProcess::NoWait{});
  EXPECT_EQ(refused.wait_exit(), 1);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
  const std::string log = refused.log_text();
  EXPECT_NE(log.find("Address already in use"), std::string::npos) << log;
  EXPECT_EQ(log.find("exploring"), std::string::npos) << log;
}

// A first start serves while its exploration runs: /healthz answers 503 "starting" on the bound
// port until the graph is open, then ok with the exploration listed; every log line is one JSON
// object.
TEST_F(ServeBasicsTest, AFirstStartServesWhileItExplores) {
  ServerProcess server({dir_.path() / "fresh.sqlite", {}, {"--explore-max-sim-time-s", "300"}, {}},
                       ServerProcess::NoWait{});
  int port = 0;
  for (int i = 0; i < 500 && port == 0; ++i) {
    const auto bound = server.log_lines("bound; opening the graph before serving");
    if (!bound.empty()) port = bound[0]["port"].get<int>();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_GT(port, 0) << server.log_text();
  ApiClient client(static_cast<unsigned short>(port));
  const ApiResponse starting = client.get("/healthz");
  EXPECT_TRUE(starting.status == 503u || starting.status == 200u) << starting.body;
  for (int i = 0; i < 1200 && server.log_lines("listening").empty(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_EQ(server.log_lines("listening").size(), 1u) << server.log_text();
  EXPECT_EQ(server.log_lines("listening")[0]["port"], port);
  EXPECT_EQ(client.get("/healthz").json()["status"], "ok");
  const nlohmann::json explorations = client.get("/api/v1/explorations").json()["explorations"];
  ASSERT_EQ(explorations.size(), 1u);
  EXPECT_NE(explorations[0]["state"], "succeeded") << "300 s of robot time at real time";
  const auto url = server.log_lines("open the dashboard");
  ASSERT_EQ(url.size(), 1u);
  EXPECT_EQ(url[0]["url"], "http://127.0.0.1:" + std::to_string(port) + "/");
  EXPECT_EQ(server.terminate(), 0);
  std::istringstream lines(server.log_text());
  for (std::string line; std::getline(lines, line);) {
    const auto j = nlohmann::json::parse(line, nullptr, false);
    EXPECT_TRUE(!j.is_discarded() && j.is_object()) << "not a JSON line: " << line;
  }
  // The store is opened once, quietly ("starting" names the SQLite version): no explorer of its
  // own opens it a second time any more.
  EXPECT_TRUE(server.log_lines("library").empty()) << server.log_text();
}

TEST_F(ServeBasicsTest, BadConfigurationExitsTwoNamingTheSource) {
  const std::filesystem::path config = dir_.path() / "config.json";
  std::ofstream(config) << R"({"port": 0, "colour": "blue"})";
  ServerProcess unknown_key({db(), {}, {"--config", config.string()}, {}}, ServerProcess::NoWait{});
  EXPECT_EQ(unknown_key.wait_exit(), 2);
  EXPECT_NE(unknown_key.log_text().find("unknown key 'colour'"), std::string::npos);

  ServerProcess bad_env({db(), {}, {}, {{"VLPG_IO_THREADS", "two"}}}, ServerProcess::NoWait{});
  EXPECT_EQ(bad_env.wait_exit(), 2);
  EXPECT_NE(bad_env.log_text().find("VLPG_IO_THREADS"), std::string::npos);

  ServerProcess bad_flag({db(), {}, {"--colour", "blue"}, {}}, ServerProcess::NoWait{});
  EXPECT_EQ(bad_flag.wait_exit(), 2);

  std::ofstream(config) << R"({"port": "8080"})";
  ServerProcess wrong_type({db(), {}, {"--config", config.string()}, {}}, ServerProcess::NoWait{});
  EXPECT_EQ(wrong_type.wait_exit(), 2);
  EXPECT_NE(wrong_type.log_text().find("expected an integer"), std::string::npos);
}

TEST_F(ServeBasicsTest, PrecedenceIsDefaultsThenFileThenEnvironmentThenFlags) {
  // The file sets a 1 KiB body limit and 0 = ephemeral port; the environment overrides the
  // limit to 2 KiB; a flag would win over both (the harness passes --port 0 as a flag).
  const std::filesystem::path config = dir_.path() / "config.json";
  std::ofstream(config) << R"({"port": 1, "body_limit_bytes": 1024, "top_k": 7})";
  ServerProcess server(
      {db(), {}, {"--config", config.string()}, {{"VLPG_BODY_LIMIT_BYTES", "2048"}}});
  ApiClient client(server.port());
  const std::string padding(1500, ' ');
  const ApiResponse under = client.post("/api/v1/viewpoints", "{\"object\":\"stove\"}" + padding);
  EXPECT_EQ(under.status, 200u) << under.body;  // 1.5 KiB passes the environment's 2 KiB.
  EXPECT_EQ(under.json()["k"], 7);              // top_k from the file.
  const ApiResponse over =
      client.post("/api/v1/viewpoints", "{\"object\":\"stove\"}" + std::string(3000, ' '));
  EXPECT_EQ(over.status, 413u);
  EXPECT_EQ(over.error_code(), "body_too_large");
}

TEST_F(ServeBasicsTest, StaticFilesServeTheWebRootAndNothingOutsideIt) {
  const std::filesystem::path root = dir_.path() / "web";
  std::filesystem::create_directories(root / "js");
  std::ofstream(root / "index.html") << "<!doctype html><title>vlpg</title>";
  std::ofstream(root / "js" / "app.js") << "export const x = 1;";
  std::ofstream(dir_.path() / "secret.txt") << "TOP-SECRET-CONTENT";
  std::filesystem::create_symlink(dir_.path() / "secret.txt", root / "leak.txt");
  ServerProcess server({db(), root, {}, {}});
  ApiClient client(server.port());
  const ApiResponse index = client.get("/");
  EXPECT_EQ(index.status, 200u);
  EXPECT_EQ(index.headers.at("content-type"), "text/html; charset=utf-8");
  EXPECT_EQ(index.body, "<!doctype html><title>vlpg</title>");
  const ApiResponse js = client.get("/js/app.js");
  EXPECT_EQ(js.status, 200u);
  EXPECT_EQ(js.headers.at("content-type"), "text/javascript; charset=utf-8");
  EXPECT_EQ(client.get("/missing.css").status, 404u);
  for (const char* escape :
       {"/../secret.txt", "/js/../../secret.txt", "/%2e%2e/secret.txt",
        "/js/%2E%2E/%2e%2e/secret.txt", "/leak.txt", "//etc/passwd", "/%2fetc%2fpasswd"}) {
    const ApiResponse r = client.raw(std::string("GET ") + escape +
                                     " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n");
    EXPECT_EQ(r.status, 404u) << escape;
    EXPECT_EQ(r.body.find("TOP-SECRET"), std::string::npos) << escape;
  }
  EXPECT_EQ(
      client
          .raw("GET /a%5c..%5csecret.txt HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n")
          .status,
      400u);
  EXPECT_EQ(client.post("/index.html", std::string("{}")).status, 405u);
}

TEST_F(ServeBasicsTest, AClientThatStallsMidHeaderIsDisconnected) {
  ServerProcess server({db(), {}, {"--read-timeout-s", "0.5"}, {}});
  net::io_context ioc;
  tcp::socket socket(ioc);
  socket.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), server.port()));
  net::write(socket, net::buffer(std::string("GET /healthz HTTP/1.1\r\nHost: 127.0.0.1\r\n")));
  const auto start = std::chrono::steady_clock::now();
  char byte = 0;
  boost::system::error_code ec;
  socket.read_some(net::buffer(&byte, 1), ec);  // Blocks until the server hangs up.
  const double waited =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_TRUE(ec == net::error::eof || ec == net::error::connection_reset) << ec.message();
  EXPECT_GT(waited, 0.3);
  EXPECT_LT(waited, 5.0);
  ApiClient client(server.port());
  EXPECT_EQ(client.get("/healthz").status, 200u);  // The service itself is unaffected.
}

TEST_F(ServeBasicsTest, ExpectContinueGetsA100BeforeTheBody) {
  ServerProcess server({db(), {}, {}, {}});
  net::io_context ioc;
  beast::tcp_stream stream(ioc);
  stream.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), server.port()));
  const std::string body = R"({"object": "stove"})";
  net::write(stream, net::buffer("POST /api/v1/viewpoints HTTP/1.1\r\nHost: 127.0.0.1\r\n"
                                 "Content-Type: application/json\r\nExpect: 100-continue\r\n"
                                 "Content-Length: " +
                                 std::to_string(body.size()) + "\r\n\r\n"));
  beast::flat_buffer buffer;
  bhttp::response<bhttp::empty_body> interim;
  bhttp::read(stream, buffer, interim);
  EXPECT_EQ(interim.result_int(), 100u);
  net::write(stream, net::buffer(body));
  bhttp::response<bhttp::string_body> final_response;
  bhttp::read(stream, buffer, final_response);
  EXPECT_EQ(final_response.result_int(), 200u) << final_response.body();
}

TEST_F(ServeBasicsTest, UnknownRoutesAndMethodsGiveJsonErrors) {
  ServerProcess server({db(), {}, {}, {}});
  ApiClient client(server.port());
  const ApiResponse missing = client.get("/api/v1/nothing");
  EXPECT_EQ(missing.status, 404u);
  EXPECT_EQ(missing.error_code(), "not_found");
  const ApiResponse method = client.del("/api/v1/graph");
  EXPECT_EQ(method.status, 405u);
  EXPECT_EQ(method.error_code(), "method_not_allowed");
  EXPECT_EQ(method.headers.at("allow"), "GET");
  const ApiResponse garbage = client.raw("NOT HTTP\r\n\r\n");
  EXPECT_EQ(garbage.status, 400u);
}

}  // namespace
}  // namespace vlpg::testing
