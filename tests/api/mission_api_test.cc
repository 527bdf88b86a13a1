// Missions over real HTTP and WebSocket against `vlpg-nav serve` with the in-process simulated
// robot (sped up): "view the stove" to success, cancel, bad inputs, resync by seq, the history
// after a restart, and shutdown with a mission in flight.

#include <gtest/gtest.h>

#include <thread>

#include "tests/api/api_client.h"
#include "tests/api/server_process.h"

namespace vlpg::testing {
namespace {

using nlohmann::json;
using std::chrono::milliseconds;

class MissionApiTest : public ::testing::Test {
 protected:
  void SetUp() override { seed_default_graph(dir_.path() / "graph.sqlite"); }
  ServerProcess::Config config(std::vector<std::string> args = {"--sim-rate", "20"}) const {
    return {dir_.path() / "graph.sqlite", {}, std::move(args), {}};
  }
  TempDir dir_;
};

TEST_F(MissionApiTest, ViewTheStoveSucceedsAndIsCentred) {
  ServerProcess server(config());
  ApiClient client(server.port());
  StreamClient stream(server.port());
  stream.subscribe({"events", "pose"});
  const json graph_before = client.get("/api/v1/graph").json();
  const ApiResponse accepted = client.post("/api/v1/missions", json{{"text", "view the stove"}});
  ASSERT_EQ(accepted.status, 202u) << accepted.body;
  const json a = accepted.json();
  EXPECT_EQ(a["object"], "stove");
  EXPECT_EQ(a["state"], "accepted");
  EXPECT_EQ(accepted.headers.at("location"), "/api/v1/missions/" + a["id"].dump());

  const json done = wait_for_mission(client, a["id"].get<int>(), "succeeded");
  ASSERT_EQ(done["state"], "succeeded") << done.dump(2);
  const json& result = done["result"];
  EXPECT_TRUE(result["in_view"].get<bool>());
  EXPECT_LT(result["angular_error_deg"].get<double>(), 20.0);
  EXPECT_GT(result["sae"].get<double>(), 0.9);
  EXPECT_LT(result["pixel_error_px"].get<double>(), 40.0);
  EXPECT_FALSE(result["viewpoints"].empty());
  // The views the mission added are linked by odometry edges, one per node after the first.
  const json graph_after = client.get("/api/v1/graph").json();
  const int added = graph_after["nodes"].get<int>() - graph_before["nodes"].get<int>();
  ASSERT_GT(added, 1) << graph_after.dump();
  EXPECT_EQ(graph_after["edges"].get<int>() - graph_before["edges"].get<int>(), added - 1);
  // What was seen, with the frame it ended on (boxed) saved with the mission and served.
  EXPECT_EQ(result["seen"]["object"], "stove");
  EXPECT_TRUE(result["seen"]["detected"].get<bool>());
  EXPECT_TRUE(result["seen"]["in_view"].get<bool>());
  EXPECT_EQ(result["seen"]["detection"]["label"], "stove");
  EXPECT_EQ(result["summary"], "the stove is in view");
  const std::string frame_path = "/api/v1/missions/" + a["id"].dump() + "/frame.jpg";
  EXPECT_EQ(result["seen"]["frame"], frame_path);
  const ApiResponse frame = client.get(frame_path);
  ASSERT_EQ(frame.status, 200u);
  EXPECT_EQ(frame.headers.at("content-type"), "image/jpeg");
  ASSERT_GT(frame.body.size(), 1000u);
  EXPECT_EQ(frame.body.substr(0, 2), "\xFF\xD8");

  // The stream carried pose and the mission's events, seq increasing, ending in "succeeded".
  bool saw_pose = false;
  std::int64_t last_seq = 0;
  std::string last_type;
  for (int i = 0; i < 2000 && last_type != "succeeded"; ++i) {
    const auto m = stream.read(milliseconds(3000));
    ASSERT_TRUE(m) << "stream ended before the mission's last event";
    if ((*m)["topic"] == "pose") saw_pose = true;
    if ((*m)["topic"] != "events") continue;
    EXPECT_GT((*m)["seq"].get<std::int64_t>(), last_seq);
    last_seq = (*m)["seq"].get<std::int64_t>();
    last_type = (*m)["data"]["type"].get<std::string>();
  }
  EXPECT_TRUE(saw_pose);
  EXPECT_EQ(last_type, "succeeded");

  // REST resync by seq returns the same events in order.
  const json events = client.get("/api/v1/events?after_seq=0").json()["events"];
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.back()["seq"].get<std::int64_t>(), last_seq);
  EXPECT_EQ(events.back()["type"], "succeeded");
  const json later = client.get("/api/v1/events?after_seq=" + std::to_string(last_seq)).json();
  EXPECT_TRUE(later["events"].empty());
  EXPECT_EQ(server.terminate(), 0);
}

TEST_F(MissionApiTest, CancelIsIdempotentAndQueuedMissionsCancelAtOnce) {
  ServerProcess server(config({"--sim-rate", "1"}));  // Real time: the first one is still running.
  ApiClient client(server.port());
  const int first =
      client.post("/api/v1/missions", json{{"text", "view the oven"}}).json()["id"].get<int>();
  const json queued = client.post("/api/v1/missions", json{{"text", "where is my couch"}}).json();
  EXPECT_EQ(queued["queue_position"], 1);
  const int second = queued["id"].get<int>();

  const ApiResponse c2 =
      client.post("/api/v1/missions/" + std::to_string(second) + "/cancel", std::string());
  ASSERT_EQ(c2.status, 200u);
  EXPECT_EQ(c2.json()["state"], "canceled");
  const ApiResponse c1 =
      client.post("/api/v1/missions/" + std::to_string(first) + "/cancel", std::string());
  ASSERT_EQ(c1.status, 200u);
  EXPECT_TRUE(c1.json()["state"] == "canceling" || c1.json()["state"] == "canceled");
  EXPECT_EQ(wait_for_mission(client, first, "canceled")["state"], "canceled");
  const ApiResponse again =
      client.post("/api/v1/missions/" + std::to_string(first) + "/cancel", std::string());
  EXPECT_EQ(again.status, 200u);
  EXPECT_EQ(again.json()["state"], "canceled") << "cancel is idempotent";
  const json list = client.get("/api/v1/missions?state=canceled").json()["missions"];
  EXPECT_EQ(list.size(), 2u);
}

TEST_F(MissionApiTest, BadInputsGetClearErrorsAndChangeNothing) {
  // Without the search an object the graph does not know ends at once (the paper's method).
  ServerProcess server(config({"--sim-rate", "20", "--search-unknown", "false"}));
  ApiClient client(server.port());
  const auto expect_error = [&](const ApiResponse& r, unsigned status, const std::string& code,
                                const std::string& field) {
    EXPECT_EQ(r.status, status) << r.body;
    EXPECT_EQ(r.error_code(), code) << r.body;
    EXPECT_EQ(r.error_field(), field) << r.body;
  };
  expect_error(client.post("/api/v1/missions", json{{"text", "hello there"}}), 422,
               "no_object_phrase", "text");
  expect_error(client.post("/api/v1/missions", std::string("{\"text\":")), 400, "malformed_json",
               "");
  expect_error(client.post("/api/v1/missions", json{{"text", 42}}), 400, "invalid_type", "text");
  expect_error(client.post("/api/v1/missions", json{{"txt", "view the stove"}}), 400,
               "unknown_field", "txt");
  expect_error(client.post("/api/v1/missions", json{{"text", std::string(600, 'a')}}), 422,
               "invalid_value", "text");
  expect_error(client.get("/api/v1/missions/999"), 404, "not_found", "id");
  expect_error(client.get("/api/v1/missions/abc"), 404, "not_found", "id");
  expect_error(client.post("/api/v1/missions/999/cancel", std::string()), 404, "not_found", "id");
  expect_error(client.get("/api/v1/missions?state=flying"), 400, "invalid_value", "state");
  EXPECT_TRUE(client.get("/api/v1/missions").json()["missions"].empty()) << "nothing was created";
  EXPECT_TRUE(client.get("/api/v1/events").json()["events"].empty());

  // An object the graph has never seen, no search: accepted, then aborted with the reason.
  const int id =
      client.post("/api/v1/missions", json{{"text", "view the spaceship"}}).json()["id"].get<int>();
  const json m = wait_for_mission(client, id, "aborted");
  EXPECT_EQ(m["state"], "aborted");
  EXPECT_EQ(m["reason"], "\"spaceship\" not found in the graph");
  // Nothing was viewed: no angle and no SAE to show (they were 180 deg and 0).
  EXPECT_TRUE(m["result"]["angular_error_deg"].is_null()) << m.dump(2);
  EXPECT_TRUE(m["result"]["sae"].is_null());
  EXPECT_FALSE(m["result"]["in_view"].get<bool>());
  EXPECT_FALSE(m["result"]["seen"]["detected"].get<bool>());
  EXPECT_EQ(m["result"]["summary"], "\"spaceship\" not found in the graph");
  expect_error(client.get("/api/v1/missions/999/frame.jpg"), 404, "not_found", "id");
}

// With the search (the service's default) an object the graph does not know is searched for
// where the graph has no views: the search phase and its goals are on the stream and in the
// history, and the mission ends with why it stopped.
TEST_F(MissionApiTest, AnObjectTheGraphDoesNotKnowIsSearchedFor) {
  ServerProcess server(config());
  ApiClient client(server.port());
  StreamClient stream(server.port());
  stream.subscribe({"events"});
  const int id =
      client.post("/api/v1/missions", json{{"text", "find the spaceship"}}).json()["id"].get<int>();
  const json m = wait_for_mission(client, id, "aborted", std::chrono::seconds(120));
  ASSERT_EQ(m["state"], "aborted") << m.dump(2);
  EXPECT_EQ(m["result"]["failure"], "not_found");
  const std::string reason = m["reason"].get<std::string>();
  EXPECT_NE(reason.find("nothing left to search"), std::string::npos) << reason;
  EXPECT_LE(m["result"]["duration_s"].get<double>(), 300.0);
  EXPECT_FALSE(m["result"]["seen"]["detected"].get<bool>());

  const json events =
      client.get("/api/v1/missions/" + std::to_string(id) + "/events").json()["events"];
  bool searched = false;
  for (const json& e : events) {
    if (e["type"] == "phase" && e["payload"]["phase"] == "search") {
      searched = true;
      EXPECT_NE(
          e["payload"]["message"].get<std::string>().find("\"spaceship\" not found in the graph"),
          std::string::npos)
          << e.dump();
    }
  }
  EXPECT_TRUE(searched) << events.dump(2);
  bool streamed = false;
  for (int i = 0; i < 2000 && !streamed; ++i) {
    const auto e = stream.read(milliseconds(3000));
    ASSERT_TRUE(e) << "the stream ended before the search phase";
    streamed = (*e)["topic"] == "events" && (*e)["data"]["type"] == "phase" &&
               (*e)["data"]["phase"] == "search";
  }
  EXPECT_TRUE(streamed);
}

TEST_F(MissionApiTest, HistorySurvivesARestartAndShutdownAbortsMissionsInFlight) {
  int id = 0;
  {
    ServerProcess server(config({"--sim-rate", "1"}));
    ApiClient client(server.port());
    id = client.post("/api/v1/missions", json{{"text", "go look at the dishwasher"}})
             .json()["id"]
             .get<int>();
    wait_for_mission(client, id, "executing", std::chrono::seconds(10));
    EXPECT_EQ(server.terminate(), 0);
  }
  ServerProcess server(config());
  ApiClient client(server.port());
  const json m = client.get("/api/v1/missions/" + std::to_string(id)).json();
  EXPECT_EQ(m["state"], "aborted");
  EXPECT_NE(m["reason"].get<std::string>().find("shutting down"), std::string::npos) << m.dump();
  const json events =
      client.get("/api/v1/missions/" + std::to_string(id) + "/events").json()["events"];
  ASSERT_GE(events.size(), 3u);
  EXPECT_EQ(events.front()["type"], "accepted");
  EXPECT_EQ(events.back()["type"], "aborted");
  const std::string metrics = client.get("/metrics").body;
  EXPECT_NE(metrics.find("vlpg_missions{state=\"aborted\"} 1"), std::string::npos) << metrics;
}

}  // namespace
}  // namespace vlpg::testing
