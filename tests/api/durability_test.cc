// Acknowledged writes survive a kill -9 of `vlpg-nav serve`; a first start explores.

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <thread>

#include "db/graph_store.h"
#include "tests/api/api_client.h"
#include "tests/api/api_test_util.h"
#include "tests/api/server_process.h"

namespace vlpg::testing {
namespace {

using nlohmann::json;

TEST(DurabilityTest, EveryAcknowledgedInsertSurvivesKillNine) {
  TempDir dir;
  const std::filesystem::path db = dir.path() / "graph.sqlite";
  seed_default_graph(db);
  std::vector<int> acknowledged;
  int nodes_before = 0;
  {
    ServerProcess server({db, {}, {}, {}});
    ApiClient probe(server.port());
    const json graph = probe.get("/api/v1/graph").json();
    nodes_before = graph["nodes"].get<int>();
    const int dim = graph["dim"].get<int>();
    std::mutex mutex;
    std::atomic<bool> stop{false};
    // Two writers stream inserts until the server dies under them.
    std::vector<std::thread> writers;
    for (int w = 0; w < 2; ++w) {
      writers.emplace_back([&, w] {
        ApiClient client(server.port());
        for (int i = 0; !stop; ++i) {
          try {
            const auto e = random_embedding(dim, static_cast<std::uint64_t>(w * 100000 + i));
            const ApiResponse r =
                client.post("/api/v1/graph/nodes", node_body(1.0 + 0.01 * i, 2.0, 0.1 * w, e));
            if (r.status != 201u) continue;
            const std::lock_guard lock(mutex);
            acknowledged.push_back(r.json()["id"].get<int>());
          } catch (const std::exception&) {
            return;  // The server is gone.
          }
        }
      });
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    for (;;) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      const std::lock_guard lock(mutex);
      if (acknowledged.size() >= 60 || std::chrono::steady_clock::now() > deadline) break;
    }
    server.kill_hard();  // SIGKILL mid-stream: no shutdown, no checkpoint.
    stop = true;
    for (std::thread& t : writers) t.join();
  }
  ASSERT_GE(acknowledged.size(), 20u);
  std::printf("killed after %zu acknowledged inserts\n", acknowledged.size());
  EXPECT_EQ(vlpg::integrity_check(db), "ok");
  ServerProcess restarted({db, {}, {}, {}});
  ApiClient client(restarted.port());
  for (const int id : acknowledged) {
    EXPECT_EQ(client.get("/api/v1/graph/nodes/" + std::to_string(id)).status, 200u) << id;
  }
  // At most the one insert in flight per writer at the kill was committed unacknowledged.
  const int nodes_after = client.get("/api/v1/graph").json()["nodes"].get<int>();
  EXPECT_GE(nodes_after, nodes_before + static_cast<int>(acknowledged.size()));
  EXPECT_LE(nodes_after, nodes_before + static_cast<int>(acknowledged.size()) + 2);
  EXPECT_EQ(restarted.terminate(), 0);
}

TEST(DurabilityTest, FirstStartOnAnEmptyDatabaseExploresThenLaterStartsReuseIt) {
  TempDir dir;
  const std::filesystem::path db = dir.path() / "fresh.sqlite";
  const std::vector<std::string> args = {"--explore-max-sim-time-s", "60", "--sim-rate", "30"};
  int explored_nodes = 0;
  {
    // A short exploration (60 s of robot time, 30x real time) keeps the test quick; the
    // service serves while it runs, as an exploration of the robot.
    ServerProcess server({db, {}, args, {}});
    EXPECT_EQ(server.log_lines("graph is empty; exploring with the robot to build it").size(), 1u);
    ApiClient client(server.port());
    nlohmann::json row;
    for (int i = 0; i < 600; ++i) {
      row = client.get("/api/v1/explorations/1").json();
      if (row["state"] == "succeeded" || row["state"] == "aborted") break;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    ASSERT_EQ(row["state"], "succeeded") << row.dump(2);
    EXPECT_EQ(row["bounds"]["max_robot_time_s"], 60.0);
    explored_nodes = client.get("/api/v1/graph").json()["nodes"].get<int>();
    EXPECT_GT(explored_nodes, 50);
    EXPECT_EQ(row["progress"]["nodes_added"], explored_nodes);
    EXPECT_EQ(server.terminate(), 0);
  }
  ServerProcess again({db, {}, args, {}});
  EXPECT_TRUE(again.log_lines("graph is empty; exploring with the robot to build it").empty());
  ApiClient client(again.port());
  EXPECT_EQ(client.get("/api/v1/graph").json()["nodes"].get<int>(), explored_nodes);
}

}  // namespace
}  // namespace vlpg::testing
