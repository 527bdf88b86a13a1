#include "server/cli/dataset_render.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <queue>
#include <random>
#include <stdexcept>
#include <vector>

#include "core/geometry/angle.h"
#include "core/map/distance_field.h"
#include "core/nav/exploration_controller.h"
#include "core/options/option_checks.h"
#include "core/sim/column_camera.h"
#include "core/sim/frame_renderer.h"
#include "core/sim/sim_encoder.h"
#include "core/sim/sim_frame_embedding.h"
#include "core/sim/simulated_exploration.h"
#include "core/sim/simulated_robot.h"
#include "server/cli/explore_command.h"
#include "server/world/world_json.h"

namespace vlpg::server {
namespace {

constexpr double kPoseClearanceRadii = 1.25;  // Random poses keep this many robot radii of room.
constexpr int kMaxMaskObjects = 254;          // An 8-bit mask holds object index + 1.

struct FramePose {
  Pose2 pose;
  const char* source;  // "random" or "trajectory".
};

// The cells a robot of 'radius_m' can reach from 'start' on 'map', by 4-connected flood fill
// over the cells with kPoseClearanceRadii radii of clearance.
std::vector<CellIndex> reachable_cells(const OccupancyGrid& map, const Pose2& start,
                                       double radius_m) {
  const DistanceField field(map, DistanceFieldOptions{});
  const double needed = kPoseClearanceRadii * radius_m;
  std::vector<std::uint8_t> seen(static_cast<size_t>(map.width()) * map.height(), 0);
  std::vector<CellIndex> cells;
  std::queue<CellIndex> open;
  open.push(map.world_to_cell_unchecked(start.translation()));
  seen[map.linear_index(open.front())] = 1;
  while (!open.empty()) {
    const CellIndex c = open.front();
    open.pop();
    cells.push_back(c);
    for (const CellIndex n : {CellIndex{c.x + 1, c.y}, CellIndex{c.x - 1, c.y},
                              CellIndex{c.x, c.y + 1}, CellIndex{c.x, c.y - 1}}) {
      if (!map.in_bounds(n) || seen[map.linear_index(n)] || field.at(n) < needed) continue;
      seen[map.linear_index(n)] = 1;
      open.push(n);
    }
  }
  return cells;
}

std::vector<FramePose> frame_poses(const DatasetRenderOptions& o, const World& world) {
  const SimulatedRobotOptions robot = ExploreCommandOptions::exploring_robot();
  const double radius_m = robot.limits.radius_m;
  const Pose2 start = resolve_start(world.map, std::nullopt, radius_m);
  std::mt19937_64 rng(o.seed);
  const int along = static_cast<int>(std::lround(o.trajectory_fraction * o.frames));
  std::vector<FramePose> poses;
  if (along > 0) {
    // Frontier exploration of the simulated robot, as `vlpg-nav explore` drives it.
    const SimEncoder encoder(world.objects, SimEncoderOptions{});
    SimulatedRobot explorer_robot(world, start, robot);
    ExplorationController explorer(explorer_robot, sim_view_embedding(encoder, 7),
                                   ExplorationOptions{}, ExplorationCallbacks{});
    const std::vector<Pose2> trajectory = run_exploration(explorer, explorer_robot).true_trajectory;
    std::uniform_int_distribution<size_t> pick(0, trajectory.size() - 1);
    for (int i = 0; i < along; ++i) poses.push_back({trajectory[pick(rng)], "trajectory"});
  }
  const std::vector<CellIndex> cells = reachable_cells(world.map, start, radius_m);
  std::uniform_int_distribution<size_t> pick(0, cells.size() - 1);
  std::uniform_real_distribution<double> jitter(-0.5, 0.5), heading(-kPi, kPi);
  while (static_cast<int>(poses.size()) < o.frames) {
    const Eigen::Vector2d p = world.map.cell_center(cells[pick(rng)]) +
                              world.map.resolution() * Eigen::Vector2d(jitter(rng), jitter(rng));
    poses.push_back({{p.x(), p.y(), heading(rng)}, "random"});
  }
  return poses;
}

// Whether the tile of 'pose' is a test tile: a fixed hash of the tile, the same for every seed,
// so two renders of one world never put a place in both splits.
bool is_test_pose(const Pose2& pose, const DatasetRenderOptions& o) {
  const auto tx = static_cast<std::int64_t>(std::floor(pose.x / o.split_tile_m));
  const auto ty = static_cast<std::int64_t>(std::floor(pose.y / o.split_tile_m));
  std::uint64_t h = static_cast<std::uint64_t>(tx) * 0x9E3779B97F4A7C15ULL ^
                    static_cast<std::uint64_t>(ty) * 0xC2B2AE3D27D4EB4FULL;
  h ^= h >> 31;
  h *= 0xBF58476D1CE4E5B9ULL;
  h ^= h >> 29;
  return static_cast<double>(h >> 11) / 9007199254740992.0 < o.test_fraction;
}

cv::Mat object_mask(const CameraView& view, const std::vector<ColumnSpan>& spans) {
  cv::Mat mask(view.image_height, view.image_width, CV_8U, cv::Scalar(0));
  for (const ColumnSpan& s : spans) {
    if (s.object == kNoObjectHit) continue;
    for (int v = s.v_begin; v < s.v_end; ++v) {
      mask.at<std::uint8_t>(v, s.u) = static_cast<std::uint8_t>(s.object + 1);
    }
  }
  return mask;
}

nlohmann::json frame_label(const std::string& stem, const FramePose& fp, bool test,
                           const CameraView& view, const World& world) {
  nlohmann::json objects = nlohmann::json::array();
  for (const VisibleObject& v : view.objects) {
    const WorldObject& w = world.objects[static_cast<size_t>(v.object)];
    const int span = v.u_max - v.u_min + 1;
    objects.push_back({{"index", v.object},
                       {"name", w.name},
                       {"category", w.category},
                       {"aliases", w.aliases},
                       {"structural", w.structural},
                       {"share", v.image_share},
                       {"box", {v.u_min, v.v_min, v.u_max, v.v_max}},
                       {"columns", v.columns},
                       {"occluded", span > 0 ? 1.0 - static_cast<double>(v.columns) / span : 0.0},
                       {"depth_m", v.depth_m}});
  }
  return {{"frame", "frames/" + stem + ".png"},
          {"mask", "masks/" + stem + ".png"},
          {"split", test ? "test" : "train"},
          {"source", fp.source},
          {"pose", {fp.pose.x, fp.pose.y, fp.pose.theta}},
          {"width", view.image_width},
          {"height", view.image_height},
          {"objects", objects}};
}

}  // namespace

void DatasetRenderOptions::validate() const {
  const OptionChecks checks("DatasetRenderOptions");
  if (out.empty()) checks.fail("out", "is required");
  checks.require(frames >= 1, "frames", frames, ">= 1");
  checks.probability(trajectory_fraction, "trajectory_fraction");
  checks.positive(split_tile_m, "split_tile_m");
  checks.probability(test_fraction, "test_fraction");
  camera.validate();
}

int render_dataset(const DatasetRenderOptions& o, std::ostream& progress) {
  o.validate();
  const World world = load_world(o.world);
  if (world.objects.size() > kMaxMaskObjects) {
    throw std::invalid_argument(
        "dataset render: " + o.world.string() + " has " + std::to_string(world.objects.size()) +
        " objects; 8-bit masks hold at most " + std::to_string(kMaxMaskObjects));
  }
  std::filesystem::create_directories(o.out / "frames");
  std::filesystem::create_directories(o.out / "masks");
  std::ofstream labels(o.out / "labels.jsonl");
  if (!labels) throw std::runtime_error("dataset render: cannot write " + o.out.string());
  const ColumnCamera camera(world, o.camera);
  const std::vector<FramePose> poses = frame_poses(o, world);
  int tests = 0;
  std::vector<ColumnSpan> spans;
  for (size_t i = 0; i < poses.size(); ++i) {
    char stem[16];
    std::snprintf(stem, sizeof stem, "%06zu", i);
    const CameraView view = camera.render_view(poses[i].pose, spans);
    const bool test = is_test_pose(poses[i].pose, o);
    tests += test ? 1 : 0;
    if (!cv::imwrite((o.out / "frames" / (std::string(stem) + ".png")).string(),
                     render_frame(view, spans, world)) ||
        !cv::imwrite((o.out / "masks" / (std::string(stem) + ".png")).string(),
                     object_mask(view, spans))) {
      throw std::runtime_error("dataset render: cannot write frame " + std::string(stem) +
                               " under " + o.out.string());
    }
    labels << frame_label(stem, poses[i], test, view, world).dump() << "\n";
    if ((i + 1) % 100 == 0)
      progress << "\rdataset: " << (i + 1) << "/" << poses.size() << std::flush;
  }
  progress << "\rdataset: " << poses.size() << " frames of " << world_site_name(o.world) << " ("
           << tests << " test) in " << o.out.string() << "\n";
  return static_cast<int>(poses.size());
}

}  // namespace vlpg::server
