#include "server/cli/cli_options.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <string_view>

namespace vlpg::server {

double parse_double(const std::string& flag, const std::string& value, double lo) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
  if (ec != std::errc() || end != value.data() + value.size() || !std::isfinite(v) || v <= lo) {
    throw UsageError(flag + ": expected a number > " + std::to_string(lo) + ", got '" + value +
                     "'");
  }
  return v;
}

int parse_int(const std::string& flag, const std::string& value, int lo) {
  int v = 0;
  const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
  if (ec != std::errc() || end != value.data() + value.size() || v < lo) {
    throw UsageError(flag + ": expected an integer >= " + std::to_string(lo) + ", got '" + value +
                     "'");
  }
  return v;
}

Pose2 parse_pose(const std::string& flag, const std::string& value) {
  double v[3] = {0.0, 0.0, 0.0};
  const char* p = value.data();
  const char* end = value.data() + value.size();
  for (int i = 0; i < 3; ++i) {
    const auto [next, ec] = std::from_chars(p, end, v[i]);
    if (ec != std::errc() || !std::isfinite(v[i]) || (i < 2 && (next == end || *next != ','))) {
      throw UsageError(flag + ": expected x,y,theta (m, m, rad), got '" + value + "'");
    }
    p = next + (i < 2 ? 1 : 0);
  }
  if (p != end) throw UsageError(flag + ": expected x,y,theta (m, m, rad), got '" + value + "'");
  return {v[0], v[1], v[2]};
}

namespace {

// Whether 'flag' is one of the flags with a value that 'command' takes.
bool takes_value(const std::string& command, const std::string& flag) {
  static constexpr std::array<std::string_view, 16> kCommon = {
      "--world",        "--start",      "--db",           "--object",      "--k",
      "--eps",          "--spacing",    "--cluster-eps",  "--min-samples", "--range",
      "--max-time",     "--perception", "--clip-weights", "--clip-vocab",  "--clip-threads",
      "--clip-min-peak"};
  if (flag == "--spec" || flag == "--out" || flag == "--seeds") return command == "world";
  return std::find(kCommon.begin(), kCommon.end(), flag) != kCommon.end();
}

// "FIRST-LAST" or "SEED" (seeds >= 0) into o.first_seed, o.last_seed.
void parse_seed_range(const std::string& flag, const std::string& value, CliOptions& o) {
  const std::size_t dash = value.find('-');
  const std::string first = value.substr(0, dash);
  const std::string last = dash == std::string::npos ? first : value.substr(dash + 1);
  o.first_seed = static_cast<std::uint64_t>(parse_int(flag, first, 0));
  o.last_seed = static_cast<std::uint64_t>(parse_int(flag, last, 0));
  if (o.last_seed < o.first_seed) {
    throw UsageError(flag + ": expected FIRST-LAST with FIRST <= LAST, got '" + value + "'");
  }
  o.seeds_given = true;
}

}  // namespace

CliOptions parse_cli(std::span<const std::string> args) {
  CliOptions o;
  if (args.empty()) throw UsageError("missing command; the commands are:");
  o.command = args[0];
  if (o.command == "--help" || o.command == "-h") o.command = "help";
  if (o.command == "--version") o.command = "version";
  if (o.command != "demo" && o.command != "explore" && o.command != "survey" &&
      o.command != "query" && o.command != "world" && o.command != "help" &&
      o.command != "version") {
    throw UsageError("unknown command '" + o.command + "'; see --help");
  }
  std::size_t first_flag = 1;
  if (o.command == "world") {
    if (args.size() < 2 || (args[1] != "generate" && args[1] != "suite")) {
      throw UsageError(
          "world: expected 'world generate --spec FILE --out DIR' or 'world suite --seeds A-B "
          "--out DIR'");
    }
    o.world_action = args[1];
    first_flag = 2;
  }
  for (std::size_t i = first_flag; i < args.size(); ++i) {
    const std::string& flag = args[i];
    if (flag == "--json") {
      o.json = true;
      continue;
    }
    if (!takes_value(o.command, flag)) throw UsageError("unknown flag " + flag + "; see --help");
    if (i + 1 >= args.size()) throw UsageError(flag + ": missing value");
    const std::string& value = args[++i];
    if (flag == "--world") {
      o.world = value;
    } else if (flag == "--spec" && o.command == "world") {
      o.spec = value;
    } else if (flag == "--out" && o.command == "world") {
      o.out = value;
    } else if (flag == "--seeds" && o.world_action == "suite") {
      parse_seed_range(flag, value, o);
    } else if (flag == "--start") {
      o.start = parse_pose(flag, value);
    } else if (flag == "--db") {
      o.db = value;
    } else if (flag == "--object") {
      if (value.empty()) throw UsageError("--object: empty phrase");
      o.objects.push_back(value);
    } else if (flag == "--k") {
      o.top_k = parse_int(flag, value, 1);
    } else if (flag == "--eps") {
      o.novelty_eps = parse_double(flag, value, -1.0);
      if (o.novelty_eps > 1.0) throw UsageError("--eps: must be <= 1, got '" + value + "'");
    } else if (flag == "--spacing") {
      o.spacing_m = parse_double(flag, value, 0.0);
    } else if (flag == "--cluster-eps") {
      o.cluster_eps = parse_double(flag, value, 0.0);
    } else if (flag == "--min-samples") {
      o.min_samples = parse_int(flag, value, 1);
    } else if (flag == "--range") {
      o.fov_range_m = parse_double(flag, value, 0.0);
    } else if (flag == "--max-time") {
      o.max_sim_time_s = parse_double(flag, value, 0.0);
    } else if (parse_perception_flag(flag, value, o.perception)) {
    } else {
      throw UsageError("unknown flag " + flag + "; see --help");
    }
  }
  if (o.world_action == "generate" && (o.spec.empty() || o.out.empty())) {
    throw UsageError("world generate: --spec FILE and --out DIR are required");
  }
  if (o.world_action == "suite" && (o.out.empty() || !o.seeds_given)) {
    throw UsageError("world suite: --seeds FIRST-LAST and --out DIR are required");
  }
  if (o.command == "query" && o.objects.empty()) {
    throw UsageError("query: at least one --object is required");
  }
  return o;
}

std::string cli_usage() {
  return R"(vlpg-nav: find and frame objects named in plain text with a visual-language pose graph.

Commands:
  vlpg-nav serve [--config FILE] [--KEY VALUE]...  the REST/WebSocket service and the dashboard
                 on http://127.0.0.1:8080; explores the world first when the graph is empty
                 (settings: serve --help)
  vlpg-nav demo  [--world DIR] [--db FILE] [--object PHRASE]...  explore the world if the file
                 has no graph, then answer queries (default objects: stove, tv, cradle, couch)
  vlpg-nav explore [--world DIR] [--db FILE] [--eps E] [--start X,Y,THETA]  drive the simulated
                 robot by frontier exploration, insert novel views (paper eq. 2), persist them and
                 write a PNG of the map, trajectory and nodes next to the file
  vlpg-nav survey [--world DIR] [--db FILE] [--eps E] [--spacing M]  the same from a lattice of
                 viewpoints over the free space (no robot)
  vlpg-nav query [--world DIR] [--db FILE] --object PHRASE... [--k K] [--json]  rank viewpoint
                 clusters for each phrase (paper eqs. 3-4) without moving, as POST
                 /api/v1/viewpoints does; exit code 1 when a phrase is not found in the graph
  vlpg-nav eval [--world DIR] [--methods all|LIST] [--episodes N] ...  the paper's evaluation
                 (eval --help)
  vlpg-nav sim-robot --connect ws://HOST:PORT/api/v1/robot ...  the simulated robot as its own
                 process on the robot link (sim-robot --help)
  vlpg-nav world generate --spec FILE --out DIR  rasterize a world geometry spec (house.json)
                 into a world folder (map.yaml, map.pgm, objects.json)
  vlpg-nav world suite --seeds FIRST-LAST --out DIR  generate furnished floor plans, one per
                 seed (seeds < 1000 train, >= 1000 are held out), each as DIR/gen_<seed>/house.json
                 rasterized into its world folder, and DIR/suite.json (docs/world_suite.md)
  vlpg-nav --help | --version

Flags of demo, explore, survey and query:
  --world DIR     world folder with map.yaml, map.pgm, objects.json (default: the shipped
                  two_bedroom_house, found beside the executable or in /usr/share/vlpg-nav)
  --db FILE       SQLite file of the graph (default vlpg.sqlite, as serve; explore, survey and
                  demo create it, query refuses a missing one)
  --object PHRASE object to look for, repeatable ("stove", "bar stool")
  --k K           top-k nodes kept after scoring (default 20)
  --eps E         novelty threshold of eq. 2, cosine similarity (default 0.995)
  --spacing M     survey lattice spacing in metres (default 0.35)
  --start X,Y,T   explore start pose in metres and radians (default: the world's start, or the
                  nearest clear cell to (1.5, 6.2))
  --range M       camera range of the FOVs in metres (default 4)
  --cluster-eps E DBSCAN eps on (x, y, cos t, sin t) (default 0.75)
  --min-samples N DBSCAN min_samples, the point itself included (default 3)
  --max-time S    explore: stop after S seconds of robot time (default 1800)
  --json          print query results as JSON, the shape of POST /api/v1/viewpoints
)" + perception_usage();
}

}  // namespace vlpg::server
