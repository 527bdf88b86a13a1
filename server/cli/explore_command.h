#ifndef VLPG_SERVER_CLI_EXPLORE_COMMAND_H_
#define VLPG_SERVER_CLI_EXPLORE_COMMAND_H_

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>

#include "core/geometry/pose2.h"
#include "core/graph/pose_graph.h"
#include "core/map/occupancy_grid.h"
#include "core/nav/exploration_options.h"
#include "core/nav/exploration_result.h"
#include "core/sim/simulated_exploration.h"
#include "core/sim/simulated_robot.h"
#include "server/cli/perception_options.h"

namespace vlpg::server {

// `vlpg-nav explore`: frontier exploration of a world that builds the VLPG into the store.
struct ExploreCommandOptions {
  // Start pose; unset means the default world's evaluation start (1.5, 6.2, 0). A start without
  // 2 robot radii of clearance moves to the nearest cell that has it.
  std::optional<Pose2> start;
  double novelty_eps = PoseGraphOptions{}.novelty_eps;  // Paper eq. 2 threshold, in (0, 1].
  std::size_t batch_nodes = 64;                         // Nodes per insert_nodes transaction, >= 1.
  std::filesystem::path png;       // The picture; empty means <db>.explore.png.
  int png_pixels_per_cell = 3;     // Picture scale, pixels per map cell, >= 1.
  ExplorationOptions exploration;  // The exploration itself.
  // The simulated robot: it maps with its range sensor (slam, required) and its frames carry
  // the privileged view only, which is all the simulated encoder reads.
  SimulatedRobotOptions robot = exploring_robot();
  std::uint64_t encoder_seed = 7;  // Seeds the encoder noise of frame k as encoder_seed + k.

  static SimulatedRobotOptions exploring_robot();
  PerceptionOptions perception;  // The encoder of the graph (sim: camera views; clip: frames).

  // Throws std::invalid_argument naming the first field out of range.
  void validate() const;
};

// What run_explore() did, for tests and the summary line.
struct ExploreReport {
  SimulatedExplorationResult exploration;
  Pose2 start;                   // The start actually used.
  std::int64_t nodes_added = 0;  // Nodes this run persisted.
  std::int64_t graph_nodes = 0;  // Nodes of the stored graph afterwards.
  double nodes_per_100m2 = 0.0;  // nodes_added per 100 m^2 of explored free area.
  std::string site;              // Site name in the store (the world folder's name).
  std::string encoder_id;
  std::filesystem::path png;
};

// Loads the world in 'world_dir', explores it with the simulated robot, embeds its views with
// options.perception's encoder, inserts the novel views
// into the VLPG of site <folder name> in the SQLite store at 'db_path' (nodes in batches, with
// odometry edges between consecutive nodes), saves the known map as "explored" and the true map
// as "map", and writes a PNG of the known map with the trajectory and the nodes. Progress goes
// to 'progress' as \r-updated lines, then a summary. Throws on bad options, world or store.
ExploreReport explore_into_store(const std::filesystem::path& world_dir,
                                 const std::filesystem::path& db_path,
                                 const ExploreCommandOptions& options, std::ostream& progress);

// The site a world folder's graph is stored under: the folder's name.
std::string world_site_name(const std::filesystem::path& world_dir);

// The start pose exploration and evaluation use: 'requested' (default: the default world's
// evaluation start (1.5, 6.2, 0)) when it has 2 robot radii ('radius_m') of clearance, else the
// nearest cell centre within 3 m that has it. Throws std::invalid_argument when none has.
Pose2 resolve_start(const OccupancyGrid& map, const std::optional<Pose2>& requested,
                    double radius_m);

// The CLI entry point: explore_into_store(); returns the process exit code (0).
int run_explore(const std::filesystem::path& world_dir, const std::filesystem::path& db_path,
                const ExploreCommandOptions& options, std::ostream& progress);

}  // namespace vlpg::server

#endif  // VLPG_SERVER_CLI_EXPLORE_COMMAND_H_
