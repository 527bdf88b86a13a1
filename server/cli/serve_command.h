#ifndef VLPG_SERVER_CLI_SERVE_COMMAND_H_
#define VLPG_SERVER_CLI_SERVE_COMMAND_H_

#include <ostream>
#include <span>
#include <string>

namespace vlpg::server {

// `vlpg-nav serve` ('args' are the words after "serve"): resolves the configuration
// (serve_options.h), opens the graph (exploring the world first when it is empty), serves the
// REST API, the dashboard stream and the static files until SIGINT/SIGTERM, then checkpoints
// the database. Logs JSON lines to 'err'; --help prints the settings to 'out'. Returns 0 after
// a clean shutdown, 1 when the service cannot start (store, port), 2 for a bad configuration.
int run_serve(std::span<const std::string> args, std::ostream& out, std::ostream& err);

}  // namespace vlpg::server

#endif  // VLPG_SERVER_CLI_SERVE_COMMAND_H_
