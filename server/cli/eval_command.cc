#include "server/cli/eval_command.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "core/eval/eval_statistics.h"
#include "core/eval/ground_truth.h"
#include "core/eval/object_findability.h"
#include "core/sim/column_camera.h"
#include "core/sim/object_match.h"
#include "core/sim/reachable_cells.h"
#include "core/sim/sim_encoder.h"
#include "db/graph_store.h"
#include "server/cli/cli_options.h"
#include "server/cli/eval_output.h"
#include "server/cli/eval_suite.h"
#include "server/cli/explore_command.h"
#include "server/cli/shell_quote.h"
#include "server/cli/upkeep_pairs_command.h"
#include "server/world/world_json.h"

namespace vlpg::server {
namespace {

// The objects of the paper's simulation (Sec. V-C, Tables I and II).
const char* const kPaperObjects[] = {"bedside lamp",  "cradle",    "television",
                                     "beanbag",       "oven",      "dishwasher",
                                     "buddha statue", "bar stool", "coffee table"};

std::vector<std::string> split(const std::string& value) {
  std::vector<std::string> parts;
  std::stringstream in(value);
  for (std::string part; std::getline(in, part, ',');) {
    if (!part.empty()) parts.push_back(part);
  }
  return parts;
}

std::vector<std::string> objects_of(const EvalCommandOptions& o, const World& world) {
  if (!o.objects.empty()) return o.objects;
  std::vector<std::string> objects;
  if (o.all_objects) {
    std::set<std::string> seen;
    for (const WorldObject& w : world.objects) {
      if (!w.structural && w.category != "box" && seen.insert(w.category).second) {
        objects.push_back(w.category);
      }
    }
    return objects;
  }
  for (const char* name : kPaperObjects) {
    if (!objects_named_by(world.objects, name).empty()) objects.emplace_back(name);
  }
  return objects;
}

}  // namespace

std::vector<std::string> evaluable_objects(const EvalCommandOptions& o, const World& world,
                                           const Pose2& start,
                                           std::vector<std::string>& unfindable) {
  const ColumnCamera camera(world, o.runner.robot.camera);
  const std::vector<std::uint8_t> reachable =
      reachable_cells(world.map, start, o.runner.robot.limits.radius_m);
  FindabilityOptions findability;
  findability.min_visible_columns = o.runner.ground_truth.min_visible_columns;
  std::vector<std::string> objects;
  for (const std::string& object : objects_of(o, world)) {
    const auto reason = unfindable_reason(world, camera, object, reachable, findability);
    if (reason) {
      unfindable.push_back(object + ": " + *reason);
    } else {
      objects.push_back(object);
    }
  }
  return objects;
}

PoseGraph load_or_explore(const EvalCommandOptions& o, const Perception& perception,
                          std::ostream& progress) {
  const Encoder& encoder = *perception.encoder;
  bool explored = false;
  const auto open = [&] {
    GraphStore store = GraphStore::open(o.db);
    store.register_encoder(encoder.id(), encoder.dim(), perception.description);
    const SiteId site = store.ensure_site(world_site_name(o.world));
    const GraphId graph = store.ensure_graph(site, encoder.id());
    PoseGraphOptions g;
    g.encoder_id = encoder.id();
    g.dim = encoder.dim();
    // explore_into_store() saves the "explored" map last: without it the nodes are what an
    // interrupted exploration left, and episodes on them would measure a partial graph.
    explored = store.load_map(site, "explored").has_value();
    return store.load_graph(graph, g);
  };
  PoseGraph graph = open();
  if (graph.size() > 0 && !explored) {
    throw std::runtime_error("eval: " + o.db.string() + " holds " + std::to_string(graph.size()) +
                             " nodes but no finished exploration of " + world_site_name(o.world) +
                             " (interrupted?); delete it or pass another --db");
  }
  if (graph.size() > 0) return graph;
  ExploreCommandOptions explore;
  explore.start = o.start;
  explore.perception = o.perception;
  explore_into_store(o.world, o.db, explore, progress);
  return open();
}

namespace {

std::string format_duration(double seconds) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%d:%02d", static_cast<int>(seconds) / 60,
                static_cast<int>(seconds) % 60);
  return buffer;
}

}  // namespace

std::string eval_usage() {
  return R"(vlpg-nav eval: the paper's evaluation (Sec. V) with the simulated robot.
  (vlpg-nav eval upkeep --help: mission pairs with graph upkeep off and on)
  --world DIR            world folder (default: the shipped two_bedroom_house)
  --out DIR              report folder: episodes.jsonl, report.md, figures/ (default eval-out)
  --db FILE              the VLPG; explored first when empty (default <out>/graph.sqlite)
  --methods LIST|all     frontier,vlpg,vlpg_centering,vlpg_nav,vlpg_nav_fallback (default all)
  --objects LIST|paper|all  object phrases (default paper: the paper's objects in the world)
  --perturbations LIST|all  nominal,occluded,displaced,localization_noise,random_start (default all)
  --episodes N           seeds per object and perturbation (default 3)
  --seed S               first seed (default 1000; seeds below 1000 are kept for tuning)
  --jobs J               worker threads (default: the machine's cores)
  --start x,y,theta      nominal start (default as vlpg-nav explore)
  --figures N            per-episode figures written at most (default 40)
  --suite DIR            a world suite (vlpg-nav world suite): every world of the split with its
                         queries and start, each into <out>/<world>, and <out>/suite.md + suite.png
                         (SAE per method over worlds, per object size and height class)
  --split S              held_out (default, seeds >= 1000), training (seeds < 1000) or all
  --max-worlds N         the first N worlds of the split (default 0: all)
)" + perception_usage();
}

EvalCommandOptions parse_eval_options(std::span<const std::string> args) {
  EvalCommandOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& flag = args[i];
    if (i + 1 >= args.size()) throw UsageError("eval " + flag + ": missing value");
    const std::string& value = args[++i];
    if (flag == "--world") {
      o.world = value;
    } else if (flag == "--out") {
      o.out = value;
    } else if (flag == "--db") {
      o.db = value;
    } else if (flag == "--methods") {
      if (value != "all") {
        o.methods.clear();
        for (const std::string& m : split(value)) {
          const std::optional<EvalMethod> method = parse_method(m);
          if (!method) throw UsageError("eval --methods: unknown method '" + m + "'");
          o.methods.push_back(*method);
        }
      }
    } else if (flag == "--objects") {
      o.all_objects = value == "all";
      if (value != "all" && value != "paper") o.objects = split(value);
    } else if (flag == "--perturbations") {
      if (value != "all") {
        o.perturbations.clear();
        for (const std::string& p : split(value)) {
          const std::optional<Perturbation> perturbation = parse_perturbation(p);
          if (!perturbation) throw UsageError("eval --perturbations: unknown '" + p + "'");
          o.perturbations.push_back(*perturbation);
        }
      }
    } else if (flag == "--episodes") {
      o.episodes = parse_int(flag, value, 1);
    } else if (flag == "--seed") {
      o.seed = static_cast<std::uint64_t>(parse_int(flag, value, 0));
    } else if (flag == "--jobs") {
      o.jobs = parse_int(flag, value, 0);
    } else if (flag == "--start") {
      o.start = parse_pose(flag, value);
    } else if (flag == "--suite") {
      o.suite = value;
    } else if (flag == "--split") {
      if (value != "held_out" && value != "training" && value != "all") {
        throw UsageError("eval --split: expected held_out, training or all, got '" + value + "'");
      }
      o.split = value;
    } else if (flag == "--max-worlds") {
      o.max_worlds = parse_int(flag, value, 0);
    } else if (flag == "--figures") {
      o.max_episode_figures = parse_int(flag, value, 0);
    } else if (parse_perception_flag(flag, value, o.perception)) {
    } else {
      throw UsageError("eval: unknown flag '" + flag + "'; see vlpg-nav eval --help");
    }
  }
  if (o.methods.empty()) throw UsageError("eval --methods: no method given");
  if (o.perturbations.empty()) throw UsageError("eval --perturbations: none given");
  if (!o.suite.empty() && !o.db.empty()) {
    throw UsageError("eval --db: not with --suite (each world keeps <out>/<world>/graph.sqlite)");
  }
  if (o.db.empty()) o.db = o.out / "graph.sqlite";
  return o;
}

std::vector<EpisodeRecord> run_eval(const EvalCommandOptions& o, std::ostream& progress) {
  std::filesystem::create_directories(o.out);
  const World world = load_world(o.world);
  const Perception perception = make_perception(o.perception, world.objects);
  const PoseGraph graph = load_or_explore(o, perception, progress);
  const Pose2 start = resolve_start(world.map, o.start, o.runner.robot.limits.radius_m);
  const EpisodeRunner runner(world, world_site_name(o.world), graph, *perception.encoder, start,
                             o.runner, perception.detector);

  std::vector<EpisodeSpec> specs;
  std::vector<std::string> unfindable;
  for (const std::string& object : evaluable_objects(o, world, start, unfindable)) {
    for (Perturbation p : o.perturbations) {
      for (int k = 0; k < o.episodes; ++k) {
        for (EvalMethod m : o.methods) {
          specs.push_back({m, object, p, o.seed + static_cast<std::uint64_t>(k)});
        }
      }
    }
  }
  progress << "eval: " << world_site_name(o.world) << ", graph of " << graph.size() << " nodes, "
           << specs.size() << " episodes (" << o.methods.size() << " methods) from start ("
           << start.x << ", " << start.y << ", " << start.theta << ")\n";

  std::vector<std::optional<EpisodeRecord>> records(specs.size());
  std::vector<std::string> skipped;
  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  std::size_t done = 0;
  int successes = 0;
  const auto wall_start = std::chrono::steady_clock::now();
  const auto work = [&] {
    for (std::size_t i = next++; i < specs.size(); i = next++) {
      std::optional<EpisodeRecord> record;
      std::string error;
      try {
        record = runner.run(specs[i]);
      } catch (const ScenarioError& e) {
        error = e.what();
      }
      const std::lock_guard<std::mutex> lock(mutex);
      ++done;
      if (record) {
        successes += record->success ? 1 : 0;
      } else {
        skipped.push_back(std::string(to_string(specs[i].method)) + " " + specs[i].object + " " +
                          std::string(to_string(specs[i].perturbation)) + " seed " +
                          std::to_string(specs[i].seed) + ": " + error);
      }
      records[i] = std::move(record);
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
      const double eta =
          elapsed / static_cast<double>(done) * static_cast<double>(specs.size() - done);
      progress << "\reval: " << done << "/" << specs.size() << " episodes, " << successes
               << " succeeded, " << skipped.size() << " skipped, " << format_duration(elapsed)
               << " elapsed, ~" << format_duration(eta) << " left   " << std::flush;
    }
  };
  const int jobs =
      o.jobs > 0 ? o.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  std::vector<std::thread> threads;
  for (int j = 0; j < jobs; ++j) threads.emplace_back(work);
  for (std::thread& t : threads) t.join();
  progress << "\n";
  for (const std::string& s : skipped) progress << "eval: skipped " << s << "\n";
  for (const std::string& s : unfindable) progress << "eval: skipped object " << s << "\n";

  std::vector<EpisodeRecord> out;
  for (std::optional<EpisodeRecord>& r : records) {
    if (r) out.push_back(std::move(*r));
  }
  EvalReportOptions report;
  report.max_episode_figures = o.max_episode_figures;
  if (!o.command_line.empty()) report.commands.push_back(o.command_line);
  report.skipped_objects = unfindable;
  write_eval_report(out, world, o.out, report);
  for (const EvalSummary& s : summarize_by_method(out)) {
    progress << "eval: " << std::left << std::setw(18) << s.method << " SAE " << std::fixed
             << std::setprecision(3) << s.sae.mean << "  success " << s.success_rate.mean << "  ("
             << s.episodes << " episodes)\n";
  }
  progress << "eval: wrote " << (o.out / "report.md").string() << "\n";
  return out;
}

int run_eval_cli(std::span<const std::string> args, std::ostream& out, std::ostream& err) {
  if (!args.empty() && args[0] == "upkeep") return run_upkeep_pairs_cli(args.subspan(1), out, err);
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    out << eval_usage();
    return 0;
  }
  EvalCommandOptions options = parse_eval_options(args);
  options.command_line = shell_command_line("vlpg-nav eval", args);
  if (!options.suite.empty()) {
    run_eval_suite(options, err);
  } else {
    run_eval(options, err);
  }
  return 0;
}

}  // namespace vlpg::server
