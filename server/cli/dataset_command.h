#ifndef VLPG_SERVER_CLI_DATASET_COMMAND_H_
#define VLPG_SERVER_CLI_DATASET_COMMAND_H_

#include <ostream>
#include <span>
#include <string>

#include "server/cli/dataset_render.h"
#include "server/cli/dataset_score.h"

namespace vlpg::server {

// Parses the flags of `vlpg-nav dataset render` ('args' after "render"); throws UsageError.
DatasetRenderOptions parse_dataset_render_options(std::span<const std::string> args);
// ... and of `vlpg-nav dataset score` ('args' after "score").
DatasetScoreOptions parse_dataset_score_options(std::span<const std::string> args);
std::string dataset_usage();

// `vlpg-nav dataset render|score ...` ('args' after "dataset"); returns the exit code.
int run_dataset_cli(std::span<const std::string> args, std::ostream& out, std::ostream& err);

}  // namespace vlpg::server

#endif  // VLPG_SERVER_CLI_DATASET_COMMAND_H_
