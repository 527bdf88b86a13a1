// The method on a robot with pixels only, as two processes on loopback: `vlpg-nav serve --robot
// remote --perception clip` (the shipped sim_clip model) and `vlpg-nav sim-robot --pixels-only`
// (noisy odometry, its own map, JPEG frames, cmd_vel; no boxes, no privileged view). The
// service detects in the robot's frames on its detection worker; a mission finds an object.
#include <gtest/gtest.h>

#include <iostream>
#include <thread>

#include "tests/api/api_client.h"
#include "tests/api/server_process.h"

namespace vlpg::testing {
namespace {

using nlohmann::json;
using std::chrono::milliseconds;
using std::chrono::seconds;

// True: the pixels-only robot explores from an empty database through POST
// /api/v1/explorations, mapping with its own range sensor. False (a shorter local variant): the
// graph is explored in-process with CLIP (`vlpg-nav explore --perception clip`) and the robot
// plans in a saved map of the house (--known-map), as one localizing in an earlier SLAM map.
constexpr bool kExplorationsEndpoint = true;
// Every run's mission must end "succeeded" with the object in view. Before MaskCLIP boxes were
// scored on the probability scale no CLIP mission could confirm one
// (tests/api/clip_mission_test.cc); before the waypoint follower passed a waypoint only in line
// of sight of the next, 2 of 5 runs stalled where exploration had left the robot (e.g. (3.2,
// 9.0) in a bedroom), aiming past a corner. With both fixed, 4 of 4 runs succeeded (43-96 s).
constexpr bool kServiceMissionFindsIt = true;
// The in-process exploration's length: tests/server/cli/clip_path_test.cc's, after which the
// shipped model finds kMission; the robot's own exploration (the endpoint) gets 120 s.
constexpr double kExploreRobotSeconds = kExplorationsEndpoint ? 120.0 : 60.0;
// Found and confirmed after the robot's 120 s exploration. Not "stove": that exploration sees
// ~26 m^2 around the hallway and living room (18 frontiers left) and never the kitchen, so
// "stove" ends at once, "not found in the graph".
constexpr char kMission[] = "view the coffee table";
const std::string kWorld = std::string(VLPG_SOURCE_DIR) + "/server/worlds/two_bedroom_house";
constexpr double kRobotRate = 2.0;  // Robot seconds per wall second.

// The value of the first sample of 'series' (e.g. vlpg_detections_total{outcome="detected"}).
double metric(const std::string& text, const std::string& series) {
  const std::size_t at = text.find("\n" + series + " ");
  if (at == std::string::npos) return -1.0;
  return std::stod(text.substr(at + series.size() + 2));
}

// Polls GET 'path' (a mission or an exploration) until its state is an end or 'timeout' passes.
json wait_for_end(ApiClient& client, const std::string& path, seconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  json m;
  while (std::chrono::steady_clock::now() < deadline) {
    m = client.get(path).json();
    const std::string state = m.value("state", "");
    if (state == "succeeded" || state == "aborted" || state == "canceled" || state == "failed") {
      return m;
    }
    std::this_thread::sleep_for(milliseconds(250));
  }
  return m;
}

TEST(PixelsOnlyRobotTest, ServerSideDetectionFindsAnObjectForARobotWithPixelsOnly) {
  TempDir dir;
  const std::filesystem::path db = dir.path() / "graph.sqlite";
  if (!kExplorationsEndpoint) {
    const int rc =
        run_program({VLPG_CLI_PATH, "explore", "--world", kWorld, "--db", db.string(),
                     "--perception", "clip", "--max-time", std::to_string(kExploreRobotSeconds)},
                    dir.path() / "explore.log");
    ASSERT_EQ(rc, 0) << "explore failed; see " << (dir.path() / "explore.log");
  }
  // No first-start exploration: the test asks for its own, bounded one.
  ServerProcess server(
      {db, {}, {"--robot", "remote", "--perception", "clip", "--explore-on-empty", "false"}, {}},
      seconds(60));
  ApiClient client(server.port());
  const std::size_t nodes_before = client.get("/api/v1/graph").json()["nodes"].get<std::size_t>();
  if (kExplorationsEndpoint) {
    EXPECT_EQ(nodes_before, 0u) << "an empty database";
  } else {
    EXPECT_GT(nodes_before, 10u) << "the in-process CLIP exploration's graph";
  }

  std::vector<std::string> robot_args = {
      VLPG_CLI_PATH,  "sim-robot",
      "--connect",    "ws://127.0.0.1:" + std::to_string(server.port()) + "/api/v1/robot",
      "--world",      kWorld,
      "--rate",       std::to_string(kRobotRate),
      "--pixels-only"};
  if (!kExplorationsEndpoint) robot_args.push_back("--known-map");
  ChildProcess robot(robot_args, dir.path() / "robot.log");
  const auto deadline = std::chrono::steady_clock::now() + seconds(20);
  json status;
  while (std::chrono::steady_clock::now() < deadline) {
    status = client.get("/api/v1/robot").json();
    if (status["connected"].get<bool>() && !status["odometry_age_s"].is_null()) break;
    std::this_thread::sleep_for(milliseconds(50));
  }
  ASSERT_FALSE(status["odometry_age_s"].is_null()) << status.dump() << robot.log_text();
  const std::vector<json> connected = server.log_lines("robot connected");
  ASSERT_EQ(connected.size(), 1u);
  EXPECT_FALSE(connected[0]["detections"].get<bool>()) << "a pixels-only robot sends no boxes";

  if (kExplorationsEndpoint) {
    const ApiResponse started =
        client.post("/api/v1/explorations", json{{"max_robot_time_s", kExploreRobotSeconds}});
    ASSERT_EQ(started.status, 202u) << started.body;
    const json done = wait_for_end(client, "/api/v1/explorations/" + started.json()["id"].dump(),
                                   seconds(static_cast<long>(kExploreRobotSeconds)));
    std::cout << "exploration " << done["progress"].dump() << "\n";
    const std::size_t nodes_added = done["progress"]["nodes_added"].get<std::size_t>();
    EXPECT_GT(nodes_added, 10u) << done.dump(2);
    // The graph grew from the robot's frames only (the database was empty).
    EXPECT_EQ(client.get("/api/v1/graph").json()["nodes"].get<std::size_t>(), nodes_added);
  }

  const ApiResponse accepted = client.post("/api/v1/missions", json{{"text", kMission}});
  ASSERT_EQ(accepted.status, 202u) << accepted.body;
  const json done =
      wait_for_end(client, "/api/v1/missions/" + accepted.json()["id"].dump(), seconds(150));
  // The mission ran on the graph's viewpoints to its end.
  ASSERT_TRUE(done["result"].is_object()) << done.dump(2) << server.log_text();
  std::cout << "mission " << done["state"] << ": " << done["result"]["summary"] << " in "
            << done["result"]["duration_s"] << " s\n";
  const json events =
      client.get("/api/v1/missions/" + accepted.json()["id"].dump() + "/events?limit=200").json();
  bool arrived = false;  // At a viewpoint, or the object seen on the way.
  for (const json& e : events.value("events", json::array())) {
    const json& p = e["payload"];
    std::cout << "  " << p.value("stamp", 0.0) << " " << p.value("message", std::string()) << "\n";
    arrived = arrived || p.value("phase", std::string()) == "look" ||
              p.value("type", std::string()) == "detected";
  }
  if (arrived) {
    EXPECT_EQ(done["state"], "succeeded") << done.dump(2);
    EXPECT_TRUE(done["result"]["in_view"].get<bool>()) << done.dump(2);
  }
  if (kServiceMissionFindsIt) {
    EXPECT_EQ(done["state"], "succeeded") << done.dump(2) << server.log_text();
    EXPECT_TRUE(done["result"]["in_view"].get<bool>()) << done.dump(2);
  }

  // Every box came from the service's detector on the robot's frames, at the detector's pace.
  const std::string metrics = client.get("/metrics").body;
  const double detected = metric(metrics, "vlpg_detections_total{outcome=\"detected\"}");
  EXPECT_GT(detected, 20.0) << metrics;
  EXPECT_GT(metric(metrics, "vlpg_detection_rate_hz"), 2.0) << metrics;
  EXPECT_EQ(metric(metrics, "vlpg_detections_total{outcome=\"failed\"}"), 0.0);
  EXPECT_EQ(metric(metrics, "vlpg_robot_undecodable_frames_total"), 0.0) << metrics;
  std::cout << "detections " << detected << ", rate " << metric(metrics, "vlpg_detection_rate_hz")
            << " Hz, detect() " << metric(metrics, "vlpg_detection_seconds") << " s, latency "
            << metric(metrics, "vlpg_detection_latency_seconds") << " s\n";
  EXPECT_EQ(robot.stop(SIGTERM), 0) << robot.log_text();
}

}  // namespace
}  // namespace vlpg::testing
