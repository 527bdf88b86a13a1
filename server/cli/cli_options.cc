#include "server/cli/cli_options.h"

#include <charconv>
#include <cmath>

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

CliOptions parse_cli(std::span<const std::string> args) {
  CliOptions o;
  if (args.empty())
    throw UsageError("missing command (demo, explore, survey, query, world); see --help");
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
    if (args.size() < 2 || args[1] != "generate") {
      throw UsageError("world: expected 'world generate --spec FILE --out DIR'");
    }
    first_flag = 2;
  }
  for (std::size_t i = first_flag; i < args.size(); ++i) {
    const std::string& flag = args[i];
    if (flag == "--json") {
      o.json = true;
      continue;
    }
    if (i + 1 >= args.size()) throw UsageError(flag + ": missing value");
    const std::string& value = args[++i];
    if (flag == "--world") {
      o.world = value;
    } else if (flag == "--spec" && o.command == "world") {
      o.spec = value;
    } else if (flag == "--out" && o.command == "world") {
      o.out = value;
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
      throw UsageError("unknown flag '" + flag + "'; see --help");
    }
  }
  if (o.command == "world" && (o.spec.empty() || o.out.empty())) {
    throw UsageError("world generate: --spec FILE and --out DIR are required");
  }
  if (o.command == "query" && o.objects.empty()) {
    throw UsageError("query: at least one --object is required");
  }
  return o;
}

std::string cli_usage() {
  return R"(vlpg-nav: find and frame objects named in plain text with a visual-language pose graph.

Usage:
  vlpg-nav demo  [--world DIR] [--db FILE] [--object PHRASE]...  explore the world if the file
                 has no graph, then answer queries (default objects: stove, tv, cradle, couch)
  vlpg-nav explore [--world DIR] [--db FILE] [--eps E] [--start X,Y,THETA]  drive the simulated
                 robot by frontier exploration, insert novel views (paper eq. 2), persist them and
                 write a PNG of the map, trajectory and nodes next to the file
  vlpg-nav survey [--world DIR] [--db FILE] [--eps E] [--spacing M]  the same from a lattice of
                 viewpoints over the free space (no robot)
  vlpg-nav query [--world DIR] [--db FILE] --object PHRASE... [--k K] [--json]  rank viewpoint
                 clusters for each phrase (paper eqs. 3-4) without moving
  vlpg-nav world generate --spec FILE --out DIR  rasterize a world geometry spec (house.json)
                 into a world folder (map.yaml, map.pgm, objects.json)
  vlpg-nav --help | --version

Flags:
  --world DIR     world folder with map.yaml, map.pgm, objects.json
                  (default server/worlds/two_bedroom_house)
  --db FILE       SQLite file (default vlpg.db; created when missing)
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
  --json          print query results as JSON
)" + perception_usage();
}

}  // namespace vlpg::server
