#ifndef VLPG_SERVER_WORLD_WORLD_SUITE_H_
#define VLPG_SERVER_WORLD_WORLD_SUITE_H_

#include <cstdint>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "core/eval/object_findability.h"
#include "core/geometry/camera_model.h"
#include "core/geometry/pose2.h"
#include "core/sim/floorplan_options.h"

namespace vlpg::server {

// Seeds below this are the training worlds (every tuning decision), the rest the held-out ones.
inline constexpr std::uint64_t kFirstHeldOutSeed = 1000;

// An object phrase an evaluation queries in a suite world, with the classes results are
// grouped by (core/eval/object_class.h, of its first instance).
struct SuiteQuery {
  std::string object;
  std::string size_class;
  std::string height_class;
};

// One world of a suite (suite.json).
struct SuiteWorld {
  std::string name;  // Folder name, "gen_<seed>".
  std::uint64_t seed = 0;
  bool held_out = false;  // seed >= kFirstHeldOutSeed.
  Pose2 start;            // The evaluation's nominal start: the corridor's middle.
  int rooms = 0;
  int objects = 0;                  // Non-structural objects.
  std::vector<SuiteQuery> queries;  // What the evaluation asks for.
  // Categories no reachable pose can see, with the reason; never queried.
  std::vector<std::pair<std::string, std::string>> unfindable;
};

struct WorldSuiteOptions {
  FloorplanOptions floorplan;      // What the worlds are drawn from.
  CameraOptions camera;            // The robot's camera (the evaluation's), for findability.
  FindabilityOptions findability;  // Where a category counts as seeable.
  int queries_per_world = 8;       // Object phrases queried per world, >= 1.
};

// Generates the worlds of seeds 'first'..'last' into 'out_dir': per world <name>/house.json
// (the spec), rasterized by generate_world() into <name>/map.yaml, map.pgm and objects.json, so
// the world is exactly what `vlpg-nav world generate` makes of the spec; then suite.json listing
// every world of the folder (earlier runs' included) with its queries: findable categories
// (boxes excepted), taken in turn from the on-furniture, floor and high ones in an order drawn
// from the seed. Throws std::invalid_argument for bad options or last < first.
std::vector<SuiteWorld> generate_suite(std::uint64_t first, std::uint64_t last,
                                       const std::filesystem::path& out_dir,
                                       const WorldSuiteOptions& options, std::ostream& progress);

// Reads <dir>/suite.json; throws WorldFileError.
std::vector<SuiteWorld> load_suite(const std::filesystem::path& dir);

}  // namespace vlpg::server

#endif  // VLPG_SERVER_WORLD_WORLD_SUITE_H_
