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
  bool known_map = false;  // --known-map: no SLAM map, the world's whole map.
  std::filesystem::path world = default_world_dir();
  std::optional<Pose2> start;
};

constexpr double kPixelsOnlyFramePeriodS = 0.1;  // s: one frame per control period.
constexpr int kPixelsOnlyJpegQuality = 90;

constexpr char kUsage[] =
    "usage: vlpg-nav sim-robot --connect ws://HOST:PORT/api/v1/robot [options]\n"
    "The simulated robot as a separate process on the robot link (a service run with\n"
    "--robot remote drives it). Reconnects whenever the link drops; stops on SIGINT/SIGTERM.\n"
    "  --connect URL        the service's robot link (required)\n"
    "  --token TOKEN        the service's bearer token (default: $VLPG_TOKEN)\n"
    "  --world DIR          world folder (default: the shipped two_bedroom_house)\n"
    "  --start x,y,theta    start pose, m, m, rad (default: the world's default start)\n"
    "  --rate R             simulated seconds per wall second (default 1)\n"
    "  --name NAME          the robot's name in hello (default sim-robot)\n"
    "  --pixels-only        a robot as a real one is: noisy odometry, the map its range sensor\n"
    "                       builds, JPEG frames, cmd_vel; no detections (the service detects)\n"
    "  --known-map          with --pixels-only: the robot's map is a saved map of the whole\n"
    "                       world (a robot localizing in the map of an earlier SLAM run)\n"
    "  --frame-period S     a JPEG frame every S robot seconds (default 0.2; 0.1 pixels-only)\n";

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
  std::optional<double> frame_period_s;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& flag = args[i];
    if (flag == "--pixels-only" || flag == "--known-map") {
      (flag == "--pixels-only" ? a.client.pixels_only : a.known_map) = true;
      continue;
    }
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
    } else if (flag == "--frame-period") {
      frame_period_s = parse_double(flag, value, 0.0);
    } else if (flag == "--name") {
      if (value.empty() || value.size() > 64) throw UsageError("--name: 1 to 64 characters");
      a.client.name = value;
    } else {
      throw UsageError("unknown flag '" + flag + "' (sim-robot --help)");
    }
  }
  if (!connect) throw UsageError("--connect URL is required (sim-robot --help)");
  if (a.known_map && !a.client.pixels_only) {
    throw UsageError("--known-map goes with --pixels-only (sim-robot --help)");
  }
  // A detector on the service side gets a frame per control period: 10 Hz is then possible.
  a.client.frame_period_s =
      frame_period_s.value_or(a.client.pixels_only ? kPixelsOnlyFramePeriodS : 0.2);
  // The service's detector reads these pixels, not only the dashboard: less JPEG loss.
  if (a.client.pixels_only) a.client.jpeg_quality = kPixelsOnlyJpegQuality;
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
    SimulatedRobotOptions options;
    // Its own map from its range sensor, as SLAM gives, unless it has one saved.
    options.slam = a.client.pixels_only && !a.known_map;
    const Pose2 start = resolve_start(world.map, a.start, options.limits.radius_m);
    SimulatedRobot robot(std::move(world), start, options);
    log.info("sim-robot starting", {{"world", a.world.string()},
                                    {"start", {start.x, start.y, start.theta}},
                                    {"rate", a.client.rate},
                                    {"pixels_only", a.client.pixels_only},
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
