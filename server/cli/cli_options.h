#ifndef VLPG_SERVER_CLI_CLI_OPTIONS_H_
#define VLPG_SERVER_CLI_CLI_OPTIONS_H_

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/graph/pose_graph.h"
#include "core/nav/exploration_options.h"
#include "server/cli/perception_options.h"
#include "server/service/serve_options.h"

namespace vlpg::server {

// A command line that cannot be run; the message names the flag and the problem.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CliOptions {
  std::string command;  // demo | explore | survey | query | world | help | version.
  // World folder; the default world ships with the executable (install_paths.h).
  std::filesystem::path world = default_world_dir();
  std::string world_action;      // world: "generate" or "suite".
  std::filesystem::path spec;    // world generate: the geometry spec (house.json).
  std::filesystem::path out;     // world generate / suite: the folder to write.
  std::uint64_t first_seed = 0;  // world suite --seeds FIRST-LAST.
  std::uint64_t last_seed = 0;
  bool seeds_given = false;                             // world suite: --seeds was passed.
  std::filesystem::path db = kDefaultDbFile;            // SQLite file holding the graph.
  std::vector<std::string> objects;                     // Object phrases to query.
  int top_k = 20;                                       // Nodes kept after scoring.
  double novelty_eps = PoseGraphOptions{}.novelty_eps;  // Paper eq. 2 threshold.
  double spacing_m = 0.35;                              // Survey lattice spacing, metres.
  double fov_range_m = 4.0;                             // Camera range for FOVs.
  double cluster_eps = 0.75;                            // DBSCAN eps on (x, y, cos t, sin t).
  int min_samples = 3;         // DBSCAN min_samples (the point itself included).
  bool json = false;           // Print query results as JSON.
  std::optional<Pose2> start;  // explore: start pose (x, y, theta); unset = the default start.
  // explore: robot time after which exploration stops, s.
  double max_sim_time_s = ExplorationOptions{}.max_robot_time_s;
  PerceptionOptions perception;  // Encoder (and detector) of the graph: --perception sim|clip.
};

// Flag values; each throws UsageError naming 'flag' and the value. A number > 'lo':
double parse_double(const std::string& flag, const std::string& value, double lo);
// An integer >= 'lo':
int parse_int(const std::string& flag, const std::string& value, int lo);
// "x,y,theta" (metres, metres, radians):
Pose2 parse_pose(const std::string& flag, const std::string& value);

// Parses 'args' (without the program name); throws UsageError.
CliOptions parse_cli(std::span<const std::string> args);

// The --help text.
std::string cli_usage();

}  // namespace vlpg::server

#endif  // VLPG_SERVER_CLI_CLI_OPTIONS_H_
