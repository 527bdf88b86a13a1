#ifndef VLPG_SERVER_CLI_UPKEEP_PAIRS_COMMAND_H_
#define VLPG_SERVER_CLI_UPKEEP_PAIRS_COMMAND_H_

#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "core/eval/mission_pair_runner.h"
#include "server/cli/eval_command.h"

namespace vlpg::server {

// `vlpg-nav eval upkeep`: what graph upkeep buys. For every object and seed, two missions from
// one start in one perturbed world (`displaced` moves the object after the graph was built;
// `nominal` leaves the house unchanged, so every retirement is a false one), the first one's
// views offered to the graph as `serve` offers them, with upkeep off and on; a Markdown table
// of the second missions (95% intervals over seeds) on 'out', progress on 'progress'.
struct UpkeepPairsOptions {
  EvalCommandOptions eval;  // World, graph, objects, seeds, jobs, perception (the eval flags).
  MissionPairOptions pairs;
};

// Parses 'args' (after "eval upkeep"): the eval flags, with --perturbations nominal,displaced
// and --methods vlpg_nav_search (what `serve` runs) unless given, one method at most.
// Throws UsageError.
UpkeepPairsOptions parse_upkeep_pairs_options(std::span<const std::string> args);

// Runs the pairs and returns their records (both arms, off first), in a fixed order.
std::vector<MissionPairRecord> run_upkeep_pairs(const UpkeepPairsOptions& options,
                                                std::ostream& out, std::ostream& progress);

// The CLI entry point; returns the process exit code.
int run_upkeep_pairs_cli(std::span<const std::string> args, std::ostream& out, std::ostream& err);

}  // namespace vlpg::server

#endif  // VLPG_SERVER_CLI_UPKEEP_PAIRS_COMMAND_H_
