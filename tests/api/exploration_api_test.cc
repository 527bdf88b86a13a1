// Explorations over real HTTP against `vlpg-nav serve` with the in-process simulated robot
// (sped up): one runs to its bound and grows the graph, queues with missions on the one robot,
// cancels, refuses bad bodies, and a restart aborts one left unfinished.

#include <gtest/gtest.h>

#include <thread>

#include "tests/api/api_client.h"
#include "tests/api/server_process.h"

namespace vlpg::testing {
namespace {

using nlohmann::json;
using std::chrono::milliseconds;

bool terminal(const json& row) {
  const std::string s = row.value("state", "");
  return s == "succeeded" || s == "canceled" || s == "aborted";
}

json wait_for_exploration(ApiClient& client, std::int64_t id,
                          std::chrono::seconds timeout = std::chrono::seconds(120)) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  json row;
  while (std::chrono::steady_clock::now() < deadline) {
    row = client.get("/api/v1/explorations/" + std::to_string(id)).json();
    if (terminal(row)) return row;
    std::this_thread::sleep_for(milliseconds(100));
  }
  return row;
}

class ExplorationApiTest : public ::testing::Test {
 protected:
  // An empty graph that serve does not explore itself: the explorations here build it.
  ServerProcess::Config config(std::vector<std::string> args = {"--sim-rate", "40"}) const {
    args.insert(args.end(), {"--explore-on-empty", "false"});
    return {dir_.path() / "graph.sqlite", {}, std::move(args), {}};
  }
  TempDir dir_;
};

TEST_F(ExplorationApiTest, RunsToItsBoundGrowsTheGraphAndStreamsProgress) {
  ServerProcess server(config());
  ApiClient client(server.port());
  StreamClient stream(server.port());
  stream.subscribe({"events", "exploration", "graph"});
  const ApiResponse accepted = client.post("/api/v1/explorations", json{{"max_robot_time_s", 60}});
  ASSERT_EQ(accepted.status, 202u) << accepted.body;
  const json a = accepted.json();
  EXPECT_EQ(a["state"], "accepted");
  EXPECT_EQ(a["bounds"]["max_robot_time_s"], 60.0);
  EXPECT_TRUE(a["bounds"]["max_area_m2"].is_null());
  EXPECT_TRUE(a["started_at"].is_null());
  EXPECT_EQ(accepted.headers.at("location"), "/api/v1/explorations/" + a["id"].dump());

  const json done = wait_for_exploration(client, a["id"].get<int>());
  ASSERT_EQ(done["state"], "succeeded") << done.dump(2);
  EXPECT_FALSE(done["started_at"].is_null());
  EXPECT_FALSE(done["ended_at"].is_null());
  const json& result = done["result"];
  EXPECT_TRUE(result["stop"] == "max_robot_time" || result["stop"] == "no_reachable_frontier")
      << result.dump();
  EXPECT_TRUE(result["given_up"].is_array());
  const int added = done["progress"]["nodes_added"].get<int>();
  EXPECT_GT(added, 20);
  EXPECT_EQ(result["nodes_added"], added);
  EXPECT_LE(done["progress"]["robot_time_s"].get<double>(), 60.5);
  EXPECT_GT(done["progress"]["explored_m2"].get<double>(), 10.0);
  const json graph = client.get("/api/v1/graph").json();
  EXPECT_EQ(graph["nodes"], added) << "every node it added is in the graph";
  EXPECT_EQ(graph["edges"], added - 1) << "chained by odometry edges";

  // The stream: progress messages, inserted nodes, and the events in seq order.
  int progress = 0;
  int inserts = 0;
  std::string last_event;
  for (int i = 0; i < 5000 && last_event != "succeeded"; ++i) {
    const auto m = stream.read(milliseconds(3000));
    ASSERT_TRUE(m) << "stream ended before the exploration's end event";
    if ((*m)["topic"] == "exploration") {
      ++progress;
      EXPECT_EQ((*m)["data"]["exploration_id"], a["id"]);
      EXPECT_TRUE((*m)["data"]["frontiers"].is_array());
    } else if ((*m)["topic"] == "graph") {
      inserts += (*m)["data"]["op"] == "insert" ? 1 : 0;
    } else if ((*m)["topic"] == "events") {
      EXPECT_EQ((*m)["data"]["exploration_id"], a["id"]);
      last_event = (*m)["data"]["type"].get<std::string>();
    }
  }
  EXPECT_EQ(last_event, "succeeded");
  EXPECT_GT(progress, 0);
  EXPECT_EQ(inserts, added);
  const json events = client.get("/api/v1/events?after_seq=0").json()["events"];
  ASSERT_GE(events.size(), 3u);
  EXPECT_TRUE(events.front()["mission_id"].is_null());
  EXPECT_EQ(events.front()["exploration_id"], a["id"]);
  EXPECT_EQ(events.front()["type"], "accepted");
  EXPECT_EQ(events.back()["type"], "succeeded");
  EXPECT_EQ(server.terminate(), 0);
}

TEST_F(ExplorationApiTest, QueuesWithMissionsAndCancelKeepsItsNodes) {
  ServerProcess server(config({"--sim-rate", "2"}));
  ApiClient client(server.port());
  const json exploration = client.post("/api/v1/explorations", std::string()).json();
  ASSERT_EQ(exploration["state"], "accepted") << exploration.dump();
  const int id = exploration["id"].get<int>();
  EXPECT_TRUE(exploration["bounds"]["max_robot_time_s"].is_null()) << "the service's cap";
  const json mission = client.post("/api/v1/missions", json{{"text", "view the stove"}}).json();
  EXPECT_EQ(mission["queue_position"], 1) << "behind the exploration";
  json row;
  for (int i = 0; i < 100; ++i) {
    row = client.get("/api/v1/explorations/" + std::to_string(id)).json();
    if (row["progress"].value("nodes_added", 0) > 0) break;
    std::this_thread::sleep_for(milliseconds(100));
  }
  ASSERT_EQ(row["state"], "executing") << row.dump();
  const ApiResponse canceled =
      client.post("/api/v1/explorations/" + std::to_string(id) + "/cancel", std::string());
  ASSERT_EQ(canceled.status, 200u);
  const json done = wait_for_exploration(client, id);
  EXPECT_EQ(done["state"], "canceled");
  EXPECT_EQ(done["reason"], "canceled by request");
  EXPECT_EQ(done["result"]["stop"], "canceled");
  const int added = done["result"]["nodes_added"].get<int>();
  EXPECT_GT(added, 0);
  EXPECT_GE(client.get("/api/v1/graph").json()["nodes"].get<int>(), added) << "nodes stay";
  // The mission behind it runs next on the same robot.
  const json m = client.get("/api/v1/missions/" + mission["id"].dump()).json();
  EXPECT_NE(m["state"], "accepted") << m.dump();
  EXPECT_EQ(client.get("/api/v1/explorations?state=canceled").json()["explorations"].size(), 1u);
  EXPECT_EQ(client.post("/api/v1/explorations/99/cancel", std::string()).status, 404u);
  EXPECT_EQ(client.get("/api/v1/explorations/99").status, 404u);
}

TEST_F(ExplorationApiTest, BadBodiesAreRefusedNamingTheField) {
  ServerProcess server(config());
  ApiClient client(server.port());
  const auto refused = [&](const json& body, const std::string& field) {
    const ApiResponse r = client.post("/api/v1/explorations", body);
    EXPECT_EQ(r.status, 400u) << body.dump() << " " << r.body;
    EXPECT_EQ(r.json()["error"]["field"], field) << r.body;
  };
  refused(json{{"max_robot_time_s", -1}}, "max_robot_time_s");
  refused(json{{"max_robot_time_s", 0}}, "max_robot_time_s");
  refused(json{{"max_area_m2", "big"}}, "max_area_m2");
  refused(json{{"max_time", 10}}, "max_time");
  EXPECT_TRUE(client.get("/api/v1/explorations").json()["explorations"].empty());
}

TEST_F(ExplorationApiTest, AreaBoundEndsIt) {
  ServerProcess server(config());
  ApiClient client(server.port());
  const json a = client.post("/api/v1/explorations", json{{"max_area_m2", 15}}).json();
  const json done = wait_for_exploration(client, a["id"].get<int>());
  ASSERT_EQ(done["state"], "succeeded") << done.dump(2);
  EXPECT_EQ(done["result"]["stop"], "max_area");
  EXPECT_GE(done["result"]["explored_m2"].get<double>(), 15.0);
}

TEST_F(ExplorationApiTest, ARestartAbortsOneLeftUnfinished) {
  int id = 0;
  {
    ServerProcess server(config({"--sim-rate", "1"}));
    ApiClient client(server.port());
    id = client.post("/api/v1/explorations", json::object()).json()["id"].get<int>();
    for (int i = 0; i < 50; ++i) {
      if (client.get("/api/v1/explorations/" + std::to_string(id)).json()["state"] == "executing") {
        break;
      }
      std::this_thread::sleep_for(milliseconds(100));
    }
    server.kill_hard();  // No shutdown: the row stays "executing" in the file.
  }
  ServerProcess server(config());
  ApiClient client(server.port());
  const json row = client.get("/api/v1/explorations/" + std::to_string(id)).json();
  EXPECT_EQ(row["state"], "aborted");
  EXPECT_EQ(row["reason"], "service restarted");
}

}  // namespace
}  // namespace vlpg::testing
