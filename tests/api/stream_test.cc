// The dashboard stream of `vlpg-nav serve` over a real WebSocket: subscriptions, graph events
// published by the graph endpoints, and a slow client that must not grow the server.

#include <gtest/gtest.h>

#include <regex>

#include "tests/api/api_client.h"
#include "tests/api/api_test_util.h"
#include "tests/api/server_process.h"

namespace vlpg::testing {
namespace {

using nlohmann::json;
using std::chrono::milliseconds;

class StreamTest : public ::testing::Test {
 protected:
  void SetUp() override { seed_default_graph(dir_.path() / "graph.sqlite"); }
  ServerProcess::Config config(std::vector<std::string> args = {}) const {
    return {dir_.path() / "graph.sqlite", {}, std::move(args), {}};
  }

  TempDir dir_;
};

double metric(const std::string& metrics, const std::string& series) {
  const std::size_t at = metrics.find("\n" + series + " ");
  if (at == std::string::npos) return -1.0;
  return std::stod(metrics.substr(at + series.size() + 2));
}

TEST_F(StreamTest, SubscriberReceivesGraphChangesInSeqOrder) {
  ServerProcess server(config());
  ApiClient client(server.port());
  StreamClient stream(server.port());
  const json ack = stream.subscribe({"graph"});
  EXPECT_EQ(ack, (json{{"type", "subscribed"}, {"topics", {"graph"}}}));
  EXPECT_EQ(metric(client.get("/metrics").body, "vlpg_ws_clients"), 1.0);

  const json graph = client.get("/api/v1/graph").json();
  const int dim = graph["dim"].get<int>();
  const int revision = graph["revision"].get<int>();
  const ApiResponse inserted =
      client.post("/api/v1/graph/nodes", node_body(3.0, 4.0, 1.0, random_embedding(dim, 7)));
  ASSERT_EQ(inserted.status, 201u);
  const int id = inserted.json()["id"].get<int>();
  const auto insert_event = stream.read_topic("graph", milliseconds(5000));
  ASSERT_TRUE(insert_event);
  EXPECT_EQ((*insert_event)["seq"], revision + 1);
  EXPECT_EQ((*insert_event)["data"]["op"], "insert");
  EXPECT_EQ((*insert_event)["data"]["id"], id);
  EXPECT_DOUBLE_EQ((*insert_event)["data"]["pose"]["x"].get<double>(), 3.0);

  ASSERT_EQ(client.del("/api/v1/graph/nodes/" + std::to_string(id)).status, 200u);
  const auto delete_event = stream.read_topic("graph", milliseconds(5000));
  ASSERT_TRUE(delete_event);
  EXPECT_EQ((*delete_event)["seq"], revision + 2);
  EXPECT_EQ((*delete_event)["data"], (json{{"op", "delete"}, {"id", id}}));
  EXPECT_EQ(client.get("/api/v1/graph").json()["revision"], revision + 2);  // Resync point.
  // The revision is stored with the graph: after a restart the seq goes on, never back.
  ASSERT_EQ(server.terminate(), 0);
  ServerProcess restarted(config());
  EXPECT_EQ(ApiClient(restarted.port()).get("/api/v1/graph").json()["revision"], revision + 2);
}

TEST_F(StreamTest, OnlySubscribedTopicsArriveAndBadSubscriptionsGetErrors) {
  ServerProcess server(config());
  ApiClient client(server.port());
  StreamClient stream(server.port());
  const json error = stream.subscribe({"weather"});
  EXPECT_EQ(error["type"], "error");
  EXPECT_EQ(error["error"]["code"], "unknown_topic");
  stream.send(json{{"subscribe", "graph"}});
  EXPECT_EQ(stream.read(milliseconds(5000)).value()["error"]["code"], "invalid_message");
  EXPECT_EQ(stream.subscribe({"pose", "map"})["topics"], (json{"pose", "map"}));

  const int dim = client.get("/api/v1/graph").json()["dim"].get<int>();
  ASSERT_EQ(
      client.post("/api/v1/graph/nodes", node_body(3.0, 4.0, 1.0, random_embedding(dim, 8))).status,
      201u);
  // No graph message for a pose/map client (the simulated robot's pose streams meanwhile).
  const auto until = std::chrono::steady_clock::now() + milliseconds(500);
  while (std::chrono::steady_clock::now() < until) {
    const auto m = stream.read(milliseconds(100));
    if (!m) break;
    EXPECT_TRUE((*m)["topic"] == "pose" || (*m)["topic"] == "map") << m->dump();
  }
}

TEST_F(StreamTest, UpgradesElsewhereAre404) {
  ServerProcess server(config());
  ApiClient client(server.port());
  const ApiResponse r = client.raw(
      "GET /api/v1/other HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: Upgrade\r\nUpgrade: "
      "websocket\r\n"
      "Sec-WebSocket-Version: 13\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n\r\n");
  EXPECT_EQ(r.status, 404u);
}

TEST_F(StreamTest, SlowClientGetsLatestOnlyMapsAndDoesNotGrowTheServer) {
  ServerProcess server(config({"--body-limit-bytes", "4000000"}));
  ApiClient client(server.port());
  StreamClient slow(server.port(), 4096);  // Never reads after subscribing.
  ASSERT_EQ(slow.subscribe({"map"})["type"], "subscribed");
  StreamClient fast(server.port());
  ASSERT_EQ(fast.subscribe({"map"})["type"], "subscribed");

  // 600 x 600 cells: ~480 kB per published map, 200 after the warm-up ~96 MB in total.
  const int side = 600;
  const std::string cells(static_cast<std::size_t>(side * side), '\0');
  json map = {{"width", side},
              {"height", side},
              {"resolution", 0.05},
              {"origin", {{"x", 0.0}, {"y", 0.0}, {"theta", 0.0}}},
              {"data", std::string()}};
  {
    // base64 of zero bytes is 'A's.
    map["data"] = std::string(cells.size() / 3 * 4, 'A');
  }
  const auto put = [&](int i) {
    map["origin"]["x"] = i;
    const ApiResponse r = client.put("/api/v1/map", map);
    ASSERT_EQ(r.status, 200u) << r.body;
  };
  // The warm-up lets the allocator's arenas (one per server thread) reach their working size:
  // a loaded CI machine saw 16 MB of growth between the 5th and the 60th map without any queue.
  const int warm = 20;
  const int total = warm + 200;
  for (int i = 0; i < warm; ++i) put(i);
  const long rss_warm = server.rss_kb();
  for (int i = warm; i < total; ++i) put(i);
  const long rss_after = server.rss_kb();
  // Unbounded queueing would hold ~96 MB more for the slow client; bounded, it holds at most
  // the message in flight and the latest one, plus the allocator's slack.
  EXPECT_LT(rss_after - rss_warm, 32 * 1024) << rss_warm << " kB -> " << rss_after << " kB";
  const std::string metrics = client.get("/metrics").body;
  std::printf("slow client: server RSS %ld kB -> %ld kB, %.0f maps dropped\n", rss_warm, rss_after,
              metric(metrics, "vlpg_ws_dropped_messages_total{topic=\"map\"}"));
  EXPECT_GT(metric(metrics, "vlpg_ws_dropped_messages_total{topic=\"map\"}"), 10.0) << metrics;

  // The fast client ends with the newest map: latest-only never loses the last message.
  double last_x = -1.0;
  const double newest = total - 1;
  while (last_x < newest) {
    const auto m = fast.read_topic("map", milliseconds(5000));
    ASSERT_TRUE(m) << "last origin.x " << last_x;
    last_x = (*m)["data"]["origin"]["x"].get<double>();
  }
  EXPECT_EQ(last_x, newest);
}

}  // namespace
}  // namespace vlpg::testing
