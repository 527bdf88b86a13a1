#ifndef VLPG_SERVER_CLI_SIM_ROBOT_COMMAND_H_
#define VLPG_SERVER_CLI_SIM_ROBOT_COMMAND_H_

#include <ostream>
#include <span>
#include <string>

namespace vlpg::server {

// `vlpg-nav sim-robot --connect ws://HOST:PORT/api/v1/robot [--token T] [--world DIR]
// [--start x,y,theta] [--rate R] [--name NAME]`: the simulated robot as its own process on the
// robot link (README "Robot link"). Returns the exit code: 0 after SIGINT/SIGTERM, 2 for bad
// usage, 1 when the world cannot be loaded.
int run_sim_robot(std::span<const std::string> args, std::ostream& out, std::ostream& err);

}  // namespace vlpg::server

#endif  // VLPG_SERVER_CLI_SIM_ROBOT_COMMAND_H_
