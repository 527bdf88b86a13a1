#ifndef VLPG_SERVER_CLI_EVAL_COMMAND_H_
#define VLPG_SERVER_CLI_EVAL_COMMAND_H_

#include <cstdint>
#include <filesystem>
#include <optional>
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "core/eval/episode_record.h"
#include "core/eval/episode_runner.h"
#include "core/eval/eval_method.h"
#include "core/eval/scenario.h"
#include "server/cli/perception_options.h"

namespace vlpg::server {

// `vlpg-nav eval`: the paper's evaluation (Sec. V) in one world.
struct EvalCommandOptions {
  std::filesystem::path world = "server/worlds/two_bedroom_house";  // World folder.
  std::filesystem::path out = "eval-out";  // Report folder (episodes.jsonl, report.md, figures/).
  // The VLPG; built by exploration when empty or missing. Default: <out>/graph.sqlite.
  std::filesystem::path db;
  std::vector<EvalMethod> methods = all_methods();
  // Object phrases; empty means the paper's objects (Sec. V-C) that the world holds.
  std::vector<std::string> objects;
  bool all_objects = false;  // Every non-structural category of the world instead.
  std::vector<Perturbation> perturbations = {
      Perturbation::kNominal, Perturbation::kOccluded, Perturbation::kDisplaced,
      Perturbation::kLocalizationNoise, Perturbation::kRandomStart};
  int episodes = 3;              // Seeds per (object, perturbation), >= 1.
  std::uint64_t seed = 1000;     // First seed. Seeds 1-999 are for tuning; reports use >= 1000.
  int jobs = 0;                  // Worker threads; 0 = the machine's cores.
  std::optional<Pose2> start;    // Nominal start; default as `vlpg-nav explore`.
  int max_episode_figures = 40;  // Per-episode PNGs written at most.
  EpisodeRunnerOptions runner;   // Everything the episodes are run with.
  // The graph's encoder and the missions' detector (sim: camera views; clip: CLIP on frames).
  PerceptionOptions perception;
  std::string command_line;  // How the run was started, for the report.
};

// Parses the eval flags ('args' after "eval"); throws UsageError (server/cli/cli_options.h).
EvalCommandOptions parse_eval_options(std::span<const std::string> args);
std::string eval_usage();

// Runs every (method, object, perturbation, seed) episode on 'options.jobs' threads, showing
// progress on 'progress', and writes the report. Returns the records in a fixed order.
std::vector<EpisodeRecord> run_eval(const EvalCommandOptions& options, std::ostream& progress);

// The CLI entry point; returns the process exit code.
int run_eval_cli(std::span<const std::string> args, std::ostream& out, std::ostream& err);

}  // namespace vlpg::server

#endif  // VLPG_SERVER_CLI_EVAL_COMMAND_H_
