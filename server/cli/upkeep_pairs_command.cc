#include "server/cli/upkeep_pairs_command.h"

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <thread>

#include "core/eval/mission_pair_table.h"
#include "core/sim/sim_encoder.h"
#include "core/sim/sim_frame_embedding.h"
#include "server/cli/cli_options.h"
#include "server/cli/explore_command.h"
#include "server/cli/shell_quote.h"
#include "server/world/world_json.h"

namespace vlpg::server {
namespace {

constexpr std::uint64_t kViewEncoderSeed = 7;  // The simulated encoder's noise, as serve's.

bool has_flag(std::span<const std::string> args, const std::string& flag) {
  return std::find(args.begin(), args.end(), flag) != args.end();
}

std::string upkeep_usage() {
  return "vlpg-nav eval upkeep: mission pairs with graph upkeep off and on (docs/evaluation.md).\n"
         "  For every object and seed: mission 1 in the perturbed world, its views offered to\n"
         "  the graph as serve offers them; mission 2 for the same object from the same start.\n"
         "  Takes the eval flags; defaults differ: --perturbations nominal,displaced (nominal:\n"
         "  an unchanged house, every retirement a false one), --methods vlpg_nav_search "
         "(serve's;\n"
         "  one method). Prints a Markdown table and writes it to <out>/upkeep.md.\n\n" +
         eval_usage();
}

// The graph's encoding of a robot's frame, as GraphService::frame_embedding.
FrameEmbedding frame_embedding(const Encoder& encoder) {
  if (const auto* sim = dynamic_cast<const SimEncoder*>(&encoder)) {
    return sim_view_embedding(*sim, kViewEncoderSeed);
  }
  return pixel_embedding(encoder);
}

}  // namespace

UpkeepPairsOptions parse_upkeep_pairs_options(std::span<const std::string> args) {
  UpkeepPairsOptions o;
  o.eval = parse_eval_options(args);
  if (!has_flag(args, "--perturbations")) {
    o.eval.perturbations = {Perturbation::kNominal, Perturbation::kDisplaced};
  }
  if (!has_flag(args, "--methods")) o.eval.methods = {EvalMethod::kVlpgNavSearch};
  if (o.eval.methods.size() != 1 || o.eval.methods[0] == EvalMethod::kFrontier) {
    throw UsageError(
        "eval upkeep --methods: one VLPG method (the frontier baseline reads no graph)");
  }
  if (!o.eval.suite.empty()) throw UsageError("eval upkeep --suite: one world at a time");
  return o;
}

std::vector<MissionPairRecord> run_upkeep_pairs(const UpkeepPairsOptions& o, std::ostream& out,
                                                std::ostream& progress) {
  std::filesystem::create_directories(o.eval.out);
  const World world = load_world(o.eval.world);
  const Perception perception = make_perception(o.eval.perception, world.objects);
  const PoseGraph graph = load_or_explore(o.eval, perception, progress);
  const Pose2 start = resolve_start(world.map, o.eval.start, o.eval.runner.robot.limits.radius_m);
  const FrameEmbedding embed = frame_embedding(*perception.encoder);
  const MissionPairRunner runner(world, world_site_name(o.eval.world), graph, *perception.encoder,
                                 embed, start, o.eval.runner, o.pairs, perception.detector);
  std::vector<EpisodeSpec> specs;
  std::vector<std::string> unfindable;
  for (const std::string& object : evaluable_objects(o.eval, world, start, unfindable)) {
    for (const Perturbation p : o.eval.perturbations) {
      for (int k = 0; k < o.eval.episodes; ++k) {
        specs.push_back(
            {o.eval.methods[0], object, p, o.eval.seed + static_cast<std::uint64_t>(k)});
      }
    }
  }
  progress << "eval upkeep: graph of " << graph.size() << " nodes, " << specs.size()
           << " mission pairs\n";
  std::vector<std::optional<std::pair<MissionPairRecord, MissionPairRecord>>> done(specs.size());
  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  std::size_t finished = 0;
  const auto work = [&] {
    for (std::size_t i = next++; i < specs.size(); i = next++) {
      std::optional<std::pair<MissionPairRecord, MissionPairRecord>> pair;
      std::string skipped;
      try {
        pair = runner.run(specs[i]);
      } catch (const ScenarioError& e) {
        skipped = e.what();
      }
      const std::lock_guard<std::mutex> lock(mutex);
      done[i] = std::move(pair);
      progress << "\reval upkeep: " << ++finished << "/" << specs.size() << " pairs   "
               << std::flush;
      if (!skipped.empty())
        progress << "\neval upkeep: skipped " << specs[i].object << ": " << skipped << "\n";
    }
  };
  const int jobs = o.eval.jobs > 0
                       ? o.eval.jobs
                       : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  std::vector<std::thread> threads;
  for (int j = 0; j < jobs; ++j) threads.emplace_back(work);
  for (std::thread& t : threads) t.join();
  progress << "\n";
  for (const std::string& s : unfindable) progress << "eval upkeep: skipped object " << s << "\n";

  std::vector<MissionPairRecord> records;
  for (auto& pair : done) {
    if (!pair) continue;
    records.push_back(std::move(pair->first));
    records.push_back(std::move(pair->second));
  }
  const std::string tables = mission_pair_tables(records);
  out << tables;
  std::ofstream file(o.eval.out / "upkeep.md");
  file << "# Graph upkeep: mission pairs\n\n`" << o.eval.command_line << "`\n\n" << tables;
  progress << "eval upkeep: wrote " << (o.eval.out / "upkeep.md").string() << "\n";
  return records;
}

int run_upkeep_pairs_cli(std::span<const std::string> args, std::ostream& out, std::ostream& err) {
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    out << upkeep_usage();
    return 0;
  }
  UpkeepPairsOptions options = parse_upkeep_pairs_options(args);
  options.eval.command_line = shell_command_line("vlpg-nav eval upkeep", args);
  run_upkeep_pairs(options, out, err);
  return 0;
}

}  // namespace vlpg::server
