#ifndef VLPG_SERVER_CLI_CLI_H_
#define VLPG_SERVER_CLI_CLI_H_

#include <ostream>
#include <span>
#include <string>

namespace vlpg::server {

// Runs the vlpg-nav command line ('args' excludes the program name): prints results to
// 'out', progress and errors to 'err'. Returns the process exit code: 0 success, 1 failure,
// 2 bad usage.
int run_cli(std::span<const std::string> args, std::ostream& out, std::ostream& err);

}  // namespace vlpg::server

#endif  // VLPG_SERVER_CLI_CLI_H_
