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
#include "core/graph/pose_graph.h"
#include "core/sim/world.h"
#include "server/cli/perception_options.h"
#include "server/service/install_paths.h"

namespace vlpg::server {

// `vlpg-nav eval`: the paper's evaluation (Sec. V) in one world.
struct EvalCommandOptions {
  std::filesystem::path world = default_world_dir();  // World folder (the shipped house).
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
  // A world suite (`vlpg-nav world suite`): every world of 'split' ("held_out", "training" or
  // "all"), at most 'max_worlds' (0: all), with its queries and start, instead of 'world'.
  std::filesystem::path suite;
  std::string split = "held_out";
  int max_worlds = 0;
  // The graph's encoder and the missions' detector (sim: camera views; clip: CLIP on frames).
  PerceptionOptions perception;
  std::string command_line;  // How the run was started, for the report.
};

// Parses the eval flags ('args' after "eval"); throws UsageError (server/cli/cli_options.h).
EvalCommandOptions parse_eval_options(std::span<const std::string> args);
std::string eval_usage();

// The objects an evaluation of 'world' asks for ('options.objects', else the paper's objects the
// world holds, or all its categories) that some pose the robot can reach from 'start' sees
// (object_findability.h, with the robot's camera and the ground truth's column count); the
// others are appended to 'unfindable' as "<object>: <reason>" and not run.
std::vector<std::string> evaluable_objects(const EvalCommandOptions& options, const World& world,
                                           const Pose2& start,
                                           std::vector<std::string>& unfindable);

// The VLPG of 'options.world' in 'options.db' under 'perception''s encoder, explored first
// (progress on 'progress') when the file holds none. Throws std::runtime_error for a file that
// holds the nodes of an exploration that did not finish.
PoseGraph load_or_explore(const EvalCommandOptions& options, const Perception& perception,
                          std::ostream& progress);

// Runs every (method, object, perturbation, seed) episode on 'options.jobs' threads, showing
// progress on 'progress', and writes the report. Returns the records in a fixed order.
std::vector<EpisodeRecord> run_eval(const EvalCommandOptions& options, std::ostream& progress);

// The CLI entry point; returns the process exit code.
int run_eval_cli(std::span<const std::string> args, std::ostream& out, std::ostream& err);

}  // namespace vlpg::server

#endif  // VLPG_SERVER_CLI_EVAL_COMMAND_H_
