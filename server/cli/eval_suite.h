#ifndef VLPG_SERVER_CLI_EVAL_SUITE_H_
#define VLPG_SERVER_CLI_EVAL_SUITE_H_

#include <ostream>
#include <string>
#include <vector>

#include "core/eval/episode_record.h"
#include "server/cli/eval_command.h"
#include "server/world/world_suite.h"

namespace vlpg::server {

// The suite worlds 'options' selects: those of options.split in suite.json order, the first
// options.max_worlds of them (all for 0).
std::vector<SuiteWorld> selected_suite_worlds(const EvalCommandOptions& options);

// `vlpg-nav eval --suite DIR`: run_eval() on every selected world with its queries and start
// (options.objects and options.start are the suite's), each into <out>/<world>, then writes
// <out>/suite.md (SAE per method over worlds, per world, per object size and height class, the
// command) and <out>/suite.png. Returns every world's records.
std::vector<EpisodeRecord> run_eval_suite(const EvalCommandOptions& options,
                                          std::ostream& progress);

// The suite.md text of 'records' (their world and object name a query of 'worlds').
std::string suite_report_markdown(const std::vector<EpisodeRecord>& records,
                                  const std::vector<SuiteWorld>& worlds,
                                  const std::string& command_line, double wall_time_s);

}  // namespace vlpg::server

#endif  // VLPG_SERVER_CLI_EVAL_SUITE_H_
