#include "server/cli/sim_robot_command.h"

#include <cstdlib>
#include <optional>
#include <regex>

#include "server/cli/cli_options.h"
#include "server/cli/explore_command.h"
#include "server/http/json_log.h"
#include "server/robot/sim_robot_client.h"
#include "server/service/install_paths.h"
#include "server/world/world_json.h"

namespace vlpg::server {
namespace {

struct SimRobotArgs {
  robot::SimRobotClientOptions client;
  std::filesystem::path world = default_world_dir();
  std::optional<Pose2> start;
};

constexpr char kUsage[] =
    "usage: vlpg-nav sim-robot --connect ws://HOST:PORT/api/v1/robot [options]\n"
    "The simulated robot as a separate process on the robot link (a service run with\n"
    "--robot remote drives it). Reconnects whenever the link drops; stops on SIGINT/SIGTERM.\n"
    "  --connect URL        the service's robot link (required)\n"
    "  --token TOKEN        the service's bearer token (default: $VLPG_TOKEN)\n"
    "  --world DIR          world folder (default: the shipped two_bedroom_house)\n"
    "  --start x,y,theta    start pose, m, m, rad (default: the world's default start)\n"
    "  --rate R             simulated seconds per wall second (default 1)\n"
    "  --name NAME          the robot's name in hello (default sim-robot)\n";

// ws://host:port/path (no TLS: the link is meant for loopback or a private network).
void parse_url(const std::string& url, robot::SimRobotClientOptions& o) {
  static const std::regex pattern(
      R"(^ws://([A-Za-z0-9.\-]+|\[[0-9A-Fa-f:]+\]):([0-9]{1,5})(/[^\s]*)?$)");
  std::smatch m;
  if (!std::regex_match(url, m, pattern)) {
    throw UsageError("--connect: expected ws://HOST:PORT/PATH, got '" + url + "'");
  }
  o.host = m[1].str();
  if (o.host.front() == '[') o.host = o.host.substr(1, o.host.size() - 2);
  o.port = m[2].str();
  if (std::stoi(o.port) < 1 || std::stoi(o.port) > 65535) {
    throw UsageError("--connect: port must be in 1..65535, got " + o.port);
  }
  o.path = m[3].matched ? m[3].str() : robot::kRobotLinkPath;
}

SimRobotArgs parse_args(std::span<const std::string> args) {
  SimRobotArgs a;
  if (const char* token = std::getenv("VLPG_TOKEN")) a.client.token = token;
  bool connect = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& flag = args[i];
    if (i + 1 >= args.size()) throw UsageError(flag + ": expected a value (sim-robot --help)");
    const std::string& value = args[++i];
    if (flag == "--connect") {
      parse_url(value, a.client);
      connect = true;
    } else if (flag == "--token") {
      a.client.token = value;
    } else if (flag == "--world") {
      a.world = value;
    } else if (flag == "--start") {
      a.start = parse_pose(flag, value);
    } else if (flag == "--rate") {
      a.client.rate = parse_double(flag, value, 0.0);
    } else if (flag == "--name") {
      if (value.empty() || value.size() > 64) throw UsageError("--name: 1 to 64 characters");
      a.client.name = value;
    } else {
      throw UsageError("unknown flag '" + flag + "' (sim-robot --help)");
    }
  }
  if (!connect) throw UsageError("--connect URL is required (sim-robot --help)");
  return a;
}

}  // namespace

int run_sim_robot(std::span<const std::string> args, std::ostream& out, std::ostream& err) {
  for (const std::string& a : args) {
    if (a == "--help") {
      out << kUsage;
      return 0;
    }
  }
  SimRobotArgs a;
  try {
    a = parse_args(args);
  } catch (const UsageError& e) {
    err << "vlpg-nav sim-robot: " << e.what() << "\n";
    return 2;
  }
  http::JsonLog log(err);
  try {
    World world = load_world(a.world);
    const SimulatedRobotOptions options;
    const Pose2 start = resolve_start(world.map, a.start, options.limits.radius_m);
    SimulatedRobot robot(std::move(world), start, options);
    log.info("sim-robot starting", {{"world", a.world.string()},
                                    {"start", {start.x, start.y, start.theta}},
                                    {"rate", a.client.rate},
                                    {"service", a.client.host + ":" + a.client.port}});
    robot::SimRobotClient client(robot, a.client, log);
    client.run();
    return 0;
  } catch (const std::exception& e) {  // World files unreadable, start in collision.
    log.error("cannot run the simulated robot", {{"error", e.what()}});
    return 1;
  }
}

}  // namespace vlpg::server
