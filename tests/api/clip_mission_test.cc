// A service mission with the shipped sim_clip model and the in-process simulated robot confirms
// the object it drives to: MaskCLIP boxes must pass the mission's min_detection_score (a
// probability). Their score was the box region's mean cosine similarity (0.0-0.2 for a coffee
// table in plain view), so no mission ever confirmed one: `serve` aborted "view the coffee
// table" after all its viewpoints while `vlpg-nav eval` scored the same aborted mission a
// success, its end pose having the table in view.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "tests/api/api_client.h"
#include "tests/api/server_process.h"

namespace vlpg::testing {
namespace {

using nlohmann::json;

const std::string kWorld = std::string(VLPG_SOURCE_DIR) + "/server/worlds/two_bedroom_house";
// Robot time of the in-process CLIP exploration: the hallway by the start, whose views look
// into the living room at the coffee table.
constexpr char kExploreSeconds[] = "30";

TEST(ClipMissionTest, TheInProcessRobotConfirmsTheCoffeeTableWithTheShippedModel) {
  TempDir dir;
  const std::filesystem::path db = dir.path() / "graph.sqlite";
  ASSERT_EQ(run_program({VLPG_CLI_PATH, "explore", "--world", kWorld, "--db", db.string(),
                         "--perception", "clip", "--max-time", kExploreSeconds},
                        dir.path() / "explore.log"),
            0);
  ServerProcess server({db, {}, {"--robot", "sim", "--perception", "clip", "--sim-rate", "8"}, {}},
                       std::chrono::seconds(60));
  ApiClient client(server.port());
  const ApiResponse accepted =
      client.post("/api/v1/missions", json{{"text", "view the coffee table"}});
  ASSERT_EQ(accepted.status, 202u) << accepted.body;
  const std::string path = "/api/v1/missions/" + accepted.json()["id"].dump();
  json m;
  for (int i = 0; i < 600; ++i) {  // 60 s of wall time: 480 s of robot time, past the limit.
    m = client.get(path).json();
    if (m["state"] == "succeeded" || m["state"] == "aborted") break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_EQ(m["state"], "succeeded") << m.dump(2);
  EXPECT_TRUE(m["result"]["in_view"].get<bool>()) << m.dump(2);
  EXPECT_TRUE(m["result"]["seen"]["detected"].get<bool>()) << m.dump(2);
  EXPECT_GT(m["result"]["seen"]["detection"]["score"].get<double>(), 0.5) << m.dump(2);
}

}  // namespace
}  // namespace vlpg::testing
