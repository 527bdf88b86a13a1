// The robot link over real WebSockets: `vlpg-nav serve --robot remote` drives the separate
// `vlpg-nav sim-robot` process, which speaks only the link's protocol. "View the stove" to
// success; a robot killed mid-mission aborts the mission with the reason and a new one
// resumes service; a second robot is refused; bad robot messages get errors and change nothing;
// the token guards the link.

#include <gtest/gtest.h>

#include <thread>

#include "tests/api/api_client.h"
#include "tests/api/server_process.h"

namespace vlpg::testing {
namespace {

using nlohmann::json;
using std::chrono::milliseconds;
using std::chrono::seconds;

constexpr char kToken[] = "robot-link-test-token";

json hello(const std::string& name) {
  return {{"op", "hello"}, {"name", name}, {"protocol", 1}, {"capabilities", {"cmd_vel"}}};
}

json odometry(double stamp_s) {
  return {{"op", "odometry"},
          {"header",
           {{"stamp", {{"sec", static_cast<int>(stamp_s)}, {"nanosec", 0}}}, {"frame_id", "map"}}},
          {"pose",
           {{"position", {{"x", 1.5}, {"y", 6.2}, {"z", 0.0}}},
            {"orientation", {{"x", 0.0}, {"y", 0.0}, {"z", 0.0}, {"w", 1.0}}}}},
          {"twist",
           {{"linear", {{"x", 0.0}, {"y", 0.0}, {"z", 0.0}}},
            {"angular", {{"x", 0.0}, {"y", 0.0}, {"z", 0.0}}}}}};
}

class RobotLinkTest : public ::testing::Test {
 protected:
  void SetUp() override { seed_default_graph(dir_.path() / "graph.sqlite"); }

  ServerProcess::Config config() const {
    return {dir_.path() / "graph.sqlite", {}, {"--robot", "remote"}, {{"VLPG_TOKEN", kToken}}};
  }
  // `vlpg-nav sim-robot` at 'rate' x real time, connected to 'port'.
  std::unique_ptr<ChildProcess> start_robot(unsigned short port, const std::string& name,
                                            double rate = 4.0) const {
    return std::make_unique<ChildProcess>(
        std::vector<std::string>{VLPG_CLI_PATH, "sim-robot", "--connect",
                                 "ws://127.0.0.1:" + std::to_string(port) + "/api/v1/robot",
                                 "--world",
                                 std::string(VLPG_SOURCE_DIR) + "/server/worlds/two_bedroom_house",
                                 "--rate", std::to_string(rate), "--name", name},
        dir_.path() / (name + ".log"), std::map<std::string, std::string>{{"VLPG_TOKEN", kToken}});
  }
  // Polls GET /api/v1/robot until 'pred' holds or 'timeout' passes; returns the last status.
  template <typename Pred>
  static json wait_robot(ApiClient& client, Pred pred, seconds timeout = seconds(20)) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    json s;
    while (std::chrono::steady_clock::now() < deadline) {
      s = client.get("/api/v1/robot").json();
      if (pred(s)) return s;
      std::this_thread::sleep_for(milliseconds(50));
    }
    return s;
  }
  static bool ready(const json& s) {
    return s["connected"].get<bool>() && !s["odometry_age_s"].is_null();
  }
  TempDir dir_;
};

TEST_F(RobotLinkTest, ViewTheStoveOverTheLinkSucceeds) {
  ServerProcess server(config());
  ApiClient client(server.port(), kToken);
  json status = client.get("/api/v1/robot").json();
  EXPECT_EQ(status["mode"], "remote");
  EXPECT_FALSE(status["connected"].get<bool>());
  // No robot, no mission: refused, not queued for a robot that may never come.
  const ApiResponse refused = client.post("/api/v1/missions", json{{"text", "view the stove"}});
  EXPECT_EQ(refused.status, 409u) << refused.body;
  EXPECT_EQ(refused.json()["error"]["code"], "robot_unavailable");

  const auto robot = start_robot(server.port(), "robot-a");
  status = wait_robot(client, ready);
  ASSERT_TRUE(ready(status)) << status.dump() << robot->log_text();
  EXPECT_EQ(status["name"], "robot-a");
  EXPECT_EQ(status["capabilities"], json::array({"cmd_vel"}));
  // The robot's frames and odometry reach the dashboard stream (with the simulator's truth).
  StreamClient stream(server.port());
  stream.subscribe({"frame", "pose"});
  const auto frame = stream.read_topic("frame", milliseconds(5000));
  ASSERT_TRUE(frame);
  EXPECT_EQ((*frame)["data"]["width"], 640);
  EXPECT_FALSE((*frame)["data"]["jpeg"].get<std::string>().empty());
  const auto pose = stream.read_topic("pose", milliseconds(5000));
  ASSERT_TRUE(pose);
  EXPECT_TRUE((*pose)["data"]["truth"].is_object()) << pose->dump();

  const ApiResponse accepted = client.post("/api/v1/missions", json{{"text", "view the stove"}});
  ASSERT_EQ(accepted.status, 202u) << accepted.body;
  const json done =
      wait_for_mission(client, accepted.json()["id"].get<int>(), "succeeded", seconds(90));
  ASSERT_EQ(done["state"], "succeeded") << done.dump(2) << server.log_text();
  // The simulated robot reports its true pose, so the service scores the end pose as in the
  // in-process simulation.
  const json& result = done["result"];
  EXPECT_TRUE(result["in_view"].get<bool>()) << result.dump(2);
  EXPECT_LT(result["angular_error_deg"].get<double>(), 20.0);
  EXPECT_GT(result["sae"].get<double>(), 0.9);

  const std::string metrics = client.get("/metrics").body;
  EXPECT_NE(metrics.find("vlpg_robot_connected 1"), std::string::npos) << metrics;
  EXPECT_NE(metrics.find("vlpg_robot_messages_total{direction=\"in\"}"), std::string::npos);
  EXPECT_EQ(robot->stop(SIGTERM), 0) << robot->log_text();
}

TEST_F(RobotLinkTest, ADisconnectAbortsTheMissionAndAReconnectResumesService) {
  ServerProcess server(config());
  ApiClient client(server.port(), kToken);
  auto robot = start_robot(server.port(), "robot-a", 1.0);
  ASSERT_TRUE(ready(wait_robot(client, ready))) << robot->log_text();
  const ApiResponse accepted = client.post("/api/v1/missions", json{{"text", "view the stove"}});
  ASSERT_EQ(accepted.status, 202u) << accepted.body;
  const int id = accepted.json()["id"].get<int>();
  ASSERT_EQ(wait_for_mission(client, id, "executing", seconds(10))["state"], "executing");
  std::this_thread::sleep_for(milliseconds(500));
  robot->stop(SIGKILL);  // The robot vanishes: no close handshake, the TCP connection drops.

  const json aborted = wait_for_mission(client, id, "aborted", seconds(15));
  ASSERT_EQ(aborted["state"], "aborted") << aborted.dump(2);
  EXPECT_NE(aborted["reason"].get<std::string>().find("robot link lost"), std::string::npos)
      << aborted["reason"];
  EXPECT_FALSE(client.get("/api/v1/robot").json()["connected"].get<bool>());

  robot = start_robot(server.port(), "robot-b", 1.0);
  const json status = wait_robot(client, ready);
  ASSERT_TRUE(ready(status)) << robot->log_text();
  EXPECT_EQ(status["name"], "robot-b");
  EXPECT_EQ(status["connections"], 2);
  const ApiResponse next = client.post("/api/v1/missions", json{{"text", "view the tv"}});
  ASSERT_EQ(next.status, 202u) << next.body;
  const int next_id = next.json()["id"].get<int>();
  ASSERT_EQ(wait_for_mission(client, next_id, "executing", seconds(10))["state"], "executing");
  ASSERT_EQ(
      client.post("/api/v1/missions/" + std::to_string(next_id) + "/cancel", std::string()).status,
      200u);
  EXPECT_EQ(wait_for_mission(client, next_id, "canceled", seconds(10))["state"], "canceled");
}

// An exploration on a remote robot that vanishes ends aborted with the reason; what the graph
// held stays, and the robot's next connection takes the next activity.
TEST_F(RobotLinkTest, ADisconnectAbortsTheExplorationWithTheReasonAndKeepsTheGraph) {
  ServerProcess server(config());
  ApiClient client(server.port(), kToken);
  auto robot = start_robot(server.port(), "robot-a", 2.0);
  ASSERT_TRUE(ready(wait_robot(client, ready))) << robot->log_text();
  const int nodes_before = client.get("/api/v1/graph").json()["nodes"].get<int>();
  const ApiResponse accepted = client.post("/api/v1/explorations", json{{"max_robot_time_s", 600}});
  ASSERT_EQ(accepted.status, 202u) << accepted.body;
  const std::string path = "/api/v1/explorations/" + accepted.json()["id"].dump();
  json row = json::object();
  for (int i = 0; i < 100 && row.value("state", "") != "executing"; ++i) {
    row = client.get(path).json();
    std::this_thread::sleep_for(milliseconds(100));
  }
  ASSERT_EQ(row["state"], "executing") << row.dump();
  std::this_thread::sleep_for(milliseconds(500));
  robot->stop(SIGKILL);
  for (int i = 0; i < 150 && row.value("state", "") == "executing"; ++i) {
    row = client.get(path).json();
    std::this_thread::sleep_for(milliseconds(100));
  }
  ASSERT_EQ(row["state"], "aborted") << row.dump(2);
  EXPECT_NE(row["reason"].get<std::string>().find("robot link lost"), std::string::npos)
      << row["reason"];
  EXPECT_EQ(row["result"]["stop"], "aborted");
  EXPECT_GE(client.get("/api/v1/graph").json()["nodes"].get<int>(), nodes_before);
}

// A first start with a remote robot: the exploration waits queued until a robot connects.
TEST_F(RobotLinkTest, AFirstStartsExplorationWaitsForTheRemoteRobot) {
  ServerProcess server({dir_.path() / "empty.sqlite",
                        {},
                        {"--robot", "remote", "--explore-max-sim-time-s", "30"},
                        {{"VLPG_TOKEN", kToken}}});
  ApiClient client(server.port(), kToken);
  std::this_thread::sleep_for(milliseconds(500));
  json row = client.get("/api/v1/explorations/1").json();
  ASSERT_EQ(row["state"], "accepted") << row.dump();
  auto robot = start_robot(server.port(), "robot-a", 4.0);
  for (int i = 0; i < 200 && row.value("state", "") == "accepted"; ++i) {
    row = client.get("/api/v1/explorations/1").json();
    std::this_thread::sleep_for(milliseconds(100));
  }
  EXPECT_NE(row["state"], "accepted") << row.dump() << robot->log_text();
}

TEST_F(RobotLinkTest, AMissionIsRefusedUntilTheConnectedRobotHasSentOdometry) {
  ServerProcess server(config());
  ApiClient client(server.port(), kToken);
  StreamClient robot(server.port(), 0, "/api/v1/robot", kToken);
  robot.send(hello("silent"));
  ASSERT_EQ(robot.read(milliseconds(5000)).value()["op"], "welcome");
  const json status = wait_robot(client, [](const json& s) { return s["connected"].get<bool>(); });
  ASSERT_TRUE(status["connected"].get<bool>()) << status.dump();
  ASSERT_TRUE(status["odometry_age_s"].is_null()) << status.dump();
  // Connected but silent: refused with the reason (README), not accepted and aborted later.
  const ApiResponse refused = client.post("/api/v1/missions", json{{"text", "view the stove"}});
  EXPECT_EQ(refused.status, 409u) << refused.body;
  EXPECT_EQ(refused.json()["error"]["code"], "robot_unavailable") << refused.body;
  EXPECT_NE(refused.body.find("odometry"), std::string::npos) << refused.body;
  EXPECT_TRUE(client.get("/api/v1/missions").json()["missions"].empty()) << "nothing was queued";

  robot.send(odometry(1.0));
  ASSERT_TRUE(ready(wait_robot(client, ready, seconds(5))));
  const ApiResponse accepted = client.post("/api/v1/missions", json{{"text", "view the stove"}});
  ASSERT_EQ(accepted.status, 202u) << accepted.body;
  const int id = accepted.json()["id"].get<int>();
  ASSERT_EQ(client.post("/api/v1/missions/" + std::to_string(id) + "/cancel", std::string()).status,
            200u);
  const json canceled = wait_for_mission(client, id, "canceled", seconds(10));
  EXPECT_EQ(canceled["state"], "canceled") << canceled.dump(2);
}

TEST_F(RobotLinkTest, AQueuedMissionWaitsForAReconnectedRobotsOdometryInsteadOfAborting) {
  ServerProcess server(config());
  ApiClient client(server.port(), kToken);
  const std::string path = "/api/v1/robot";
  int first = 0;
  int second = 0;
  {
    StreamClient robot(server.port(), 0, path, kToken);
    robot.send(hello("robot-a"));
    ASSERT_EQ(robot.read(milliseconds(5000)).value()["op"], "welcome");
    robot.send(odometry(1.0));
    ASSERT_TRUE(ready(wait_robot(client, ready, seconds(5))));
    const ApiResponse a = client.post("/api/v1/missions", json{{"text", "view the stove"}});
    ASSERT_EQ(a.status, 202u) << a.body;
    first = a.json()["id"].get<int>();
    ASSERT_EQ(wait_for_mission(client, first, "executing", seconds(10))["state"], "executing");
    const ApiResponse b = client.post("/api/v1/missions", json{{"text", "view the tv"}});
    ASSERT_EQ(b.status, 202u) << b.body;
    EXPECT_EQ(b.json()["queue_position"], 1);
    second = b.json()["id"].get<int>();
  }  // robot-a goes away: the running mission is aborted, the queued one must not start yet.
  EXPECT_EQ(wait_for_mission(client, first, "aborted", seconds(10))["state"], "aborted");
  StreamClient robot(server.port(), 0, path, kToken);
  robot.send(hello("robot-b"));
  ASSERT_EQ(robot.read(milliseconds(5000)).value()["op"], "welcome");
  ASSERT_TRUE(
      wait_robot(client, [](const json& s) { return s["connected"].get<bool>(); })["connected"]
          .get<bool>());
  std::this_thread::sleep_for(milliseconds(1500));  // Several worker cycles without odometry.
  const json waiting = client.get("/api/v1/missions/" + std::to_string(second)).json();
  EXPECT_EQ(waiting["state"], "accepted") << waiting.dump(2);
  robot.send(odometry(2.0));
  EXPECT_EQ(wait_for_mission(client, second, "executing", seconds(10))["state"], "executing");
  ASSERT_EQ(
      client.post("/api/v1/missions/" + std::to_string(second) + "/cancel", std::string()).status,
      200u);
  EXPECT_EQ(wait_for_mission(client, second, "canceled", seconds(10))["state"], "canceled");
}

TEST_F(RobotLinkTest, ASecondRobotIsRefusedAndBadMessagesGetErrors) {
  ServerProcess server(config());
  ApiClient client(server.port(), kToken);
  // The link is a mutating endpoint: no token, no upgrade.
  const ApiResponse anonymous =
      ApiClient(server.port())
          .raw(
              "GET /api/v1/robot HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: Upgrade\r\nUpgrade: "
              "websocket\r\n"
              "Sec-WebSocket-Version: 13\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n\r\n");
  EXPECT_EQ(anonymous.status, 401u) << anonymous.body;

  auto robot = start_robot(server.port(), "robot-a");
  ASSERT_TRUE(ready(wait_robot(client, ready))) << robot->log_text();
  const std::string path = "/api/v1/robot";
  {
    StreamClient second(server.port(), 0, path, kToken);
    second.send(hello("intruder"));
    const auto reply = second.read(milliseconds(5000));
    ASSERT_TRUE(reply);
    EXPECT_EQ((*reply)["error"]["code"], "robot_already_connected") << reply->dump();
    EXPECT_FALSE(second.read(milliseconds(5000)));
    EXPECT_EQ(second.close_code(), 4009);
  }
  EXPECT_EQ(client.get("/api/v1/robot").json()["name"], "robot-a");  // Still driving robot-a.
  EXPECT_EQ(robot->stop(SIGTERM), 0) << robot->log_text();
  wait_robot(client, [](const json& s) { return !s["connected"].get<bool>(); });
  {
    StreamClient rude(server.port(), 0, path, kToken);
    rude.send(odometry(1.0));
    const auto reply = rude.read(milliseconds(5000));
    ASSERT_TRUE(reply);
    EXPECT_EQ((*reply)["error"]["code"], "hello_first");
    EXPECT_FALSE(rude.read(milliseconds(5000)));
    EXPECT_EQ(rude.close_code(), 4002);
  }
  StreamClient raw(server.port(), 0, path, kToken);
  raw.send(hello("raw"));
  EXPECT_EQ(raw.read(milliseconds(5000)).value()["op"], "welcome");
  const auto expect_error = [&raw](const std::string& text, const std::string& code,
                                   const std::string& field) {
    raw.send_text(text);
    auto reply = raw.read(milliseconds(5000));
    // The service also commands the idle robot (a stop once it connects): not replies.
    while (reply && (*reply)["op"] != "error") reply = raw.read(milliseconds(5000));
    ASSERT_TRUE(reply) << text;
    EXPECT_EQ((*reply)["op"], "error") << reply->dump();
    EXPECT_EQ((*reply)["error"]["code"], code) << reply->dump();
    EXPECT_EQ((*reply)["error"].value("field", ""), field) << reply->dump();
  };
  expect_error("{not json", "malformed_json", "");
  json bad = odometry(2.0);
  bad["pose"]["position"]["x"] = "one";
  expect_error(bad.dump(), "invalid_type", "pose.position.x");
  bad = odometry(2.0);
  bad["pose"]["orientation"]["w"] = 2.0;
  expect_error(bad.dump(), "invalid_value", "pose.orientation");
  bad = odometry(2.0);
  bad["header"]["stamp"]["nanosec"] = 2000000000;
  expect_error(bad.dump(), "invalid_value", "header.stamp.nanosec");
  expect_error(json{{"op", "teleport"}}.dump(), "unknown_op", "op");
  expect_error(hello("again").dump(), "already_greeted", "op");
  const json map = {{"op", "map"},
                    {"header", odometry(2.0)["header"]},
                    {"map",
                     {{"width", 2},
                      {"height", 2},
                      {"resolution", 0.05},
                      {"origin", {{"x", 0}, {"y", 0}, {"theta", 0}}},
                      {"data", "AAA="}}}};
  expect_error(map.dump(), "invalid_value", "map.data");
  // None of it changed what the service knows of the robot; the service still serves.
  json status = client.get("/api/v1/robot").json();
  EXPECT_TRUE(status["odometry_age_s"].is_null()) << status.dump();
  EXPECT_EQ(status["invalid_messages"], 7) << status.dump();
  EXPECT_EQ(client.get("/healthz").status, 200u);
  raw.send(odometry(3.0));
  status = wait_robot(client, ready, seconds(5));
  EXPECT_TRUE(ready(status)) << status.dump();
}

// Issue 14.6: whatever the first message is, if it is not a valid hello the robot gets the
// error and the close 4002 the README promises; a robot that then says hello is served.
TEST_F(RobotLinkTest, AFirstMessageThatIsNotAValidHelloGetsItsErrorAndClose4002) {
  ServerProcess server(config());
  ApiClient client(server.port(), kToken);
  const auto expect_refused = [&server](const auto& send, const std::string& code) {
    StreamClient robot(server.port(), 0, "/api/v1/robot", kToken);
    send(robot);
    const auto reply = robot.read(milliseconds(5000));
    ASSERT_TRUE(reply) << code;
    EXPECT_EQ((*reply)["op"], "error") << reply->dump();
    EXPECT_EQ((*reply)["error"]["code"], code) << reply->dump();
    EXPECT_FALSE(robot.read(milliseconds(5000)));
    EXPECT_EQ(robot.close_code(), 4002) << code;
  };
  expect_refused([](StreamClient& r) { r.send_text("garbage, not JSON"); }, "malformed_json");
  expect_refused([](StreamClient& r) { r.send_binary(std::string("\x00\xff\x01", 3)); },
                 "malformed_json");
  json nameless = hello("");
  expect_refused([&nameless](StreamClient& r) { r.send(nameless); }, "invalid_value");
  json status = client.get("/api/v1/robot").json();
  EXPECT_FALSE(status["connected"].get<bool>());
  EXPECT_EQ(status["invalid_messages"], 3) << status.dump();

  StreamClient robot(server.port(), 0, "/api/v1/robot", kToken);
  robot.send(hello("after"));
  EXPECT_EQ(robot.read(milliseconds(5000)).value()["op"], "welcome");
  robot.send_binary("{}");  // After hello: an error, and the link stays up.
  auto reply = robot.read(milliseconds(5000));
  while (reply && (*reply)["op"] != "error") reply = robot.read(milliseconds(5000));
  ASSERT_TRUE(reply);
  EXPECT_EQ((*reply)["error"]["code"], "malformed_json");
  robot.send(odometry(1.0));
  EXPECT_TRUE(ready(wait_robot(client, ready, seconds(5))));
}

}  // namespace
}  // namespace vlpg::testing
