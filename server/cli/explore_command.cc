#include "server/cli/explore_command.h"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/map/distance_field.h"
#include "core/nav/exploration_controller.h"
#include "core/options/option_checks.h"
#include "core/perception/frame_embedding.h"
#include "core/sim/sim_encoder.h"
#include "core/sim/sim_frame_embedding.h"
#include "db/graph_store.h"
#include "server/service/pending_graph_writes.h"
#include "server/world/world_json.h"

namespace vlpg::server {
namespace {

const Pose2 kDefaultStart{1.5, 6.2, 0.0};  // The default world's evaluation start (worlds/README).
constexpr double kStartClearanceRadii = 2.0;  // A start needs this many robot radii of clearance.
constexpr double kStartSearchRadiusM = 3.0;   // How far a start may move to find it, m.
constexpr double kNodeTickLengthM = 0.15;     // Length of a node's heading tick in the PNG, m.

cv::Point to_pixel(const OccupancyGrid& map, const Eigen::Vector2d& p, int scale) {
  const Eigen::Vector2d g = map.world_to_grid(p) * scale;
  return {static_cast<int>(std::lround(g.x())),
          static_cast<int>(std::lround(map.height() * scale - g.y()))};
}

// The known map (unknown grey, free white, occupied black), the trajectory as a blue line and
// every node as a red dot with a tick along its heading.
void write_png(const std::filesystem::path& path, const OccupancyGrid& map,
               const std::vector<Pose2>& trajectory, const std::vector<Node>& nodes, int scale) {
  cv::Mat cells(map.height(), map.width(), CV_8UC3);
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      const CellIndex c{x, y};
      const unsigned char v = map.is_unknown(c) ? 205 : (map.is_occupied(c) ? 0 : 255);
      cells.at<cv::Vec3b>(map.height() - 1 - y, x) = {v, v, v};
    }
  }
  cv::Mat image;
  cv::resize(cells, image, {}, scale, scale, cv::INTER_NEAREST);
  std::vector<cv::Point> line;
  line.reserve(trajectory.size());
  for (const Pose2& p : trajectory) line.push_back(to_pixel(map, p.translation(), scale));
  cv::polylines(image, line, false, {255, 96, 0}, 1, cv::LINE_AA);
  for (const Node& n : nodes) {
    const Eigen::Vector2d tip =
        n.pose.translation() +
        kNodeTickLengthM * Eigen::Vector2d(std::cos(n.pose.theta), std::sin(n.pose.theta));
    const cv::Point base = to_pixel(map, n.pose.translation(), scale);
    cv::line(image, base, to_pixel(map, tip, scale), {0, 0, 220}, 1, cv::LINE_AA);
    cv::circle(image, base, 1, {0, 0, 220}, cv::FILLED);
  }
  if (!cv::imwrite(path.string(), image)) {
    throw std::runtime_error("explore: cannot write " + path.string());
  }
}

void print_progress(std::ostream& out, const ExplorationProgress& p) {
  out << "\rexplore: " << std::fixed << std::setprecision(1) << p.explored_m2 << " m^2 explored, "
      << p.nodes << " nodes, " << p.frontiers << " frontiers, " << 100.0 * p.seen_fraction
      << "% seen, sim " << p.robot_time_s << " s, wall " << p.wall_s << " s   " << std::flush;
}

// 'requested' when it has the clearance, else the nearest cell centre that has it.
Pose2 clear_start(const OccupancyGrid& map, const Pose2& requested, double radius_m) {
  const DistanceField field(map, DistanceFieldOptions{});
  const double needed = kStartClearanceRadii * radius_m;
  if (field.interpolate(requested.translation()) >= needed) return requested;
  const CellIndex center = map.world_to_cell_unchecked(requested.translation());
  const int r = static_cast<int>(std::ceil(kStartSearchRadiusM / map.resolution()));
  std::optional<Pose2> best;
  double best_d = std::numeric_limits<double>::infinity();
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      const CellIndex c{center.x + dx, center.y + dy};
      const Eigen::Vector2d p = map.cell_center(c);
      const double d = (p - requested.translation()).norm();
      if (d < best_d && map.in_bounds(c) && field.at(c) >= needed) {
        best_d = d;
        best = Pose2{p.x(), p.y(), requested.theta};
      }
    }
  }
  if (!best) {
    throw std::invalid_argument("explore: no cell within " + std::to_string(kStartSearchRadiusM) +
                                " m of the start (" + std::to_string(requested.x) + ", " +
                                std::to_string(requested.y) + ") has " + std::to_string(needed) +
                                " m of clearance");
  }
  return *best;
}

}  // namespace

std::string world_site_name(const std::filesystem::path& world_dir) {
  std::filesystem::path p = std::filesystem::absolute(world_dir).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p.filename().string();
}

Pose2 resolve_start(const OccupancyGrid& map, const std::optional<Pose2>& requested,
                    double radius_m) {
  return clear_start(map, requested.value_or(kDefaultStart), radius_m);
}

SimulatedRobotOptions ExploreCommandOptions::exploring_robot() {
  SimulatedRobotOptions robot;
  robot.slam = true;
  robot.frame_pixels = false;
  return robot;
}

void ExploreCommandOptions::validate() const {
  const OptionChecks checks("ExploreCommandOptions");
  if (start && !start->is_finite()) checks.fail("start", "must be finite");
  checks.require(novelty_eps > 0.0 && novelty_eps <= 1.0, "novelty_eps", novelty_eps, "in (0, 1]");
  checks.require(batch_nodes >= 1, "batch_nodes", static_cast<double>(batch_nodes), ">= 1");
  checks.require(png_pixels_per_cell >= 1, "png_pixels_per_cell", png_pixels_per_cell, ">= 1");
  exploration.validate();
  robot.validate();
  if (!robot.slam) checks.fail("robot.slam", "must be true: exploration needs the robot's own map");
  perception.validate();
}

ExploreReport explore_into_store(const std::filesystem::path& world_dir,
                                 const std::filesystem::path& db_path,
                                 const ExploreCommandOptions& options, std::ostream& progress) {
  options.validate();
  const World world = load_world(world_dir);
  const Perception perception = make_perception(options.perception, world.objects);
  const Encoder* encoder = perception.encoder.get();
  ExploreReport report;
  report.site = world_site_name(world_dir);
  report.encoder_id = encoder->id();
  report.start = resolve_start(world.map, options.start, options.robot.limits.radius_m);

  GraphStore store = GraphStore::open(db_path);
  store.register_encoder(encoder->id(), encoder->dim(), perception.description);
  const SiteId site = store.ensure_site(report.site);
  const GraphId graph_id = store.ensure_graph(site, encoder->id());
  PoseGraphOptions graph_options;
  graph_options.encoder_id = encoder->id();
  graph_options.dim = encoder->dim();
  graph_options.novelty_eps = options.novelty_eps;
  PoseGraph graph = store.load_graph(graph_id, graph_options);
  const std::size_t nodes_before = graph.size();

  PendingGraphWrites pending;
  std::optional<Node> previous;
  std::vector<Node> added;
  ExplorationCallbacks callbacks;
  callbacks.on_node = [&](const NodeInput& input) {
    if (!graph.test_novelty(input).inserted()) return false;
    const NodeId id = graph.add_node(input);
    const Node node = graph.nodes()[*graph.row_of(id)];
    std::optional<Edge> edge;
    if (previous) {
      edge = Edge{previous->id, id, previous->pose.inverse().compose(node.pose)};
      graph.add_edge(*edge);
    }
    pending.add(node, input.embedding, edge);
    if (pending.size() >= options.batch_nodes) pending.flush(store, graph_id);
    previous = node;
    added.push_back(node);
    return true;
  };
  callbacks.on_progress = [&](const ExplorationProgress& p) { print_progress(progress, p); };
  progress << "explore: " << report.site << " from (" << report.start.x << ", " << report.start.y
           << ", " << report.start.theta << ") into " << db_path.string() << "\n";
  // The simulated encoder reads the frame's privileged view; any other (CLIP) the painted pixels.
  const auto* sim_encoder = dynamic_cast<const SimEncoder*>(encoder);
  SimulatedRobotOptions robot_options = options.robot;
  robot_options.frame_pixels = sim_encoder == nullptr;
  SimulatedRobot robot(world, report.start, robot_options);
  ExplorationController controller(robot,
                                   sim_encoder
                                       ? sim_view_embedding(*sim_encoder, options.encoder_seed)
                                       : pixel_embedding(*encoder),
                                   options.exploration, callbacks);
  report.exploration = run_exploration(controller, robot);
  pending.flush(store, graph_id);
  store.save_map(site, "explored", report.exploration.known_map);
  store.save_map(site, "map", world.map);

  report.nodes_added = static_cast<std::int64_t>(graph.size() - nodes_before);
  report.graph_nodes = store.node_count(graph_id);
  report.nodes_per_100m2 =
      report.exploration.explored_m2 > 0.0
          ? 100.0 * static_cast<double>(report.nodes_added) / report.exploration.explored_m2
          : 0.0;
  report.png =
      options.png.empty() ? std::filesystem::path(db_path.string() + ".explore.png") : options.png;
  write_png(report.png, report.exploration.known_map, report.exploration.true_trajectory, added,
            options.png_pixels_per_cell);
  const SimulatedExplorationResult& r = report.exploration;
  progress << "\nexplore: " << (r.stop == ExplorationStop::kMaxRobotTime ? "time limit" : "done")
           << ": " << report.nodes_added << " nodes (graph " << report.graph_nodes << "), "
           << std::setprecision(1) << r.explored_m2 << " m^2 explored, " << report.nodes_per_100m2
           << " nodes per 100 m^2, sim " << r.robot_time_s << " s, wall " << r.wall_s << " s, "
           << r.driven_m << " m driven, " << r.collisions << " collisions\n"
           << "explore: camera saw " << 100.0 * r.seen_fraction << "% of "
           << static_cast<double>(r.reachable_free_cells) * r.known_map.cell_area()
           << " m^2 of connected free space (" << r.coverage_goals << " coverage viewpoints); "
           << r.given_up.size() << " patches given up\n";
  for (const CoverageGap& g : r.given_up) {
    progress << "explore:   gave up " << std::setprecision(2) << g.area_m2 << " m^2 at ("
             << g.aim.x() << ", " << g.aim.y() << "): " << g.reason << "\n";
  }
  progress << "explore: " << r.reason << "\n"
           << "explore: picture " << report.png.string() << "\n";
  return report;
}

int run_explore(const std::filesystem::path& world_dir, const std::filesystem::path& db_path,
                const ExploreCommandOptions& options, std::ostream& progress) {
  explore_into_store(world_dir, db_path, options, progress);
  return 0;
}

}  // namespace vlpg::server
