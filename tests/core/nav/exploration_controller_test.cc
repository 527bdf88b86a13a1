#include "core/nav/exploration_controller.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/sim/sim_encoder.h"
#include "core/sim/sim_frame_embedding.h"
#include "core/sim/simulated_exploration.h"

namespace vlpg {
namespace {

constexpr double kResolution = 0.05;
constexpr int kMargin = 10;  // 0.5 m of unknown around the house, cells.
constexpr int kWidth = 160 + 2 * kMargin;
constexpr int kHeight = 80 + 2 * kMargin;

WorldObject box(const std::string& name, const std::string& category, double x0, double y0,
                double x1, double y1) {
  WorldObject o;
  o.name = name;
  o.category = category;
  o.pose = {0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.0};
  o.footprint = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  o.z_min = 0.0;
  o.z_max = 0.8;
  return o;
}

// Two 4 m x 4 m rooms joined by a 1 m door, inside 0.5 m of unknown, with three boxes whose
// footprints are occupied.
World two_rooms() {
  World world{
      OccupancyGrid::filled(kWidth, kHeight, kResolution, Pose2{-0.5, -0.5, 0.0},
                            OccupancyGrid::kUnknown),
      {box("table_1", "table", 1.0, 1.0, 1.8, 1.6), box("sofa_1", "sofa", 5.0, 3.0, 6.5, 3.6),
       box("plant_1", "plant", 7.2, 0.4, 7.5, 0.7)}};
  for (int y = 0; y < 80; ++y) {
    for (int x = 0; x < 160; ++x) {
      const bool border = x == 0 || y == 0 || x == 159 || y == 79;
      const bool wall = x == 80 && (y < 30 || y >= 50);
      world.map.set_value({x + kMargin, y + kMargin},
                          border || wall ? OccupancyGrid::kOccupied : OccupancyGrid::kFree);
    }
  }
  for (const WorldObject& o : world.objects) {
    for (int y = 0; y < kHeight; ++y) {
      for (int x = 0; x < kWidth; ++x) {
        const Eigen::Vector2d c = world.map.cell_center({x, y});
        if (c.x() >= o.footprint[0].x() && c.x() <= o.footprint[2].x() &&
            c.y() >= o.footprint[0].y() && c.y() <= o.footprint[2].y()) {
          world.map.set_value({x, y}, OccupancyGrid::kOccupied);
        }
      }
    }
  }
  return world;
}

SimulatedRobotOptions mapping_robot() {
  SimulatedRobotOptions o;
  o.slam = true;
  o.frame_pixels = false;
  return o;
}

// The simulated robot from 'start' in 'world', explored to the end.
SimulatedExplorationResult explore(const World& world, const Pose2& start,
                                   const SimEncoder& encoder, const ExplorationOptions& options,
                                   ExplorationCallbacks callbacks = {}) {
  SimulatedRobot robot(world, start, mapping_robot());
  ExplorationController controller(robot, sim_view_embedding(encoder, 7), options,
                                   std::move(callbacks));
  return run_exploration(controller, robot);
}

TEST(ExplorationControllerTest, ExploresBothRoomsWithoutCollisionAndStops) {
  const World world = two_rooms();
  const SimEncoder encoder(world.objects, SimEncoderOptions{});
  const Pose2 start{1.0, 3.0, 0.0};
  PoseGraphOptions graph_options;
  graph_options.encoder_id = encoder.id();
  graph_options.dim = encoder.dim();
  PoseGraph graph(graph_options);
  std::int64_t offered = 0;
  ExplorationCallbacks callbacks;
  callbacks.on_node = [&](const NodeInput& input) {
    ++offered;
    EXPECT_EQ(input.embedding.size(), static_cast<std::size_t>(encoder.dim()));
    return graph.insert_if_novel(input).inserted();
  };
  int progress_calls = 0;
  callbacks.on_progress = [&](const ExplorationProgress&) { ++progress_calls; };
  ExplorationOptions options;
  options.max_robot_time_s = 600.0;
  const SimulatedExplorationResult r = explore(world, start, encoder, options, callbacks);

  const std::vector<std::int32_t> reachable =
      connected_free_cells(world.map, *world.map.world_to_cell(start.translation()));
  std::size_t covered = 0;
  for (const std::int32_t i : reachable) {
    covered += r.known_map.is_free(r.known_map.cell_of_index(i)) ? 1 : 0;
  }
  const double coverage = static_cast<double>(covered) / static_cast<double>(reachable.size());
  std::printf(
      "[ two rooms ] coverage %.1f%% of %.1f m^2, %lld nodes of %lld views, sim %.1f s, wall "
      "%.2f s, driven %.1f m, goals %lld reached / %lld given up\n",
      100.0 * coverage, static_cast<double>(reachable.size()) * kResolution * kResolution,
      static_cast<long long>(r.nodes_inserted), static_cast<long long>(r.nodes_offered),
      r.robot_time_s, r.wall_s, r.driven_m, static_cast<long long>(r.goals_reached),
      static_cast<long long>(r.goals_abandoned));
  EXPECT_EQ(r.stop, ExplorationStop::kNoReachableFrontier);
  EXPECT_GE(coverage, 0.95);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_EQ(r.nodes_offered, offered);
  EXPECT_EQ(r.nodes_inserted, static_cast<std::int64_t>(graph.size()));
  EXPECT_GT(r.nodes_inserted, 10);
  EXPECT_GT(progress_calls, 1);
  // One view per node period of robot time.
  EXPECT_NEAR(static_cast<double>(r.nodes_offered), r.robot_time_s / options.node_period_s, 2.0);
  EXPECT_EQ(r.trajectory.size(), r.true_trajectory.size());
  EXPECT_FALSE(r.reason.empty());
  // Camera coverage: what the camera saw is reported, and what it gave up on says why.
  EXPECT_GT(r.reachable_free_cells, 0);
  EXPECT_GE(r.seen_fraction, 0.9);
  EXPECT_LE(r.seen_fraction, 1.0);
  for (const CoverageGap& g : r.given_up) {
    EXPECT_FALSE(g.reason.empty());
    EXPECT_GT(g.area_m2, 0.0);
  }
  // The east room (past the door at x = 4 m) was visited.
  bool east = false;
  for (const Pose2& p : r.true_trajectory) east = east || p.x > 4.5;
  EXPECT_TRUE(east);
}

// With a camera range (1 m) well below the mapping sensor's (4 m), frontier exploration leaves
// free cells unseen by the camera; coverage viewpoints must go and look.
TEST(ExplorationControllerTest, CoverageDrivesToViewpointsTheFrontiersLeftUnseen) {
  const World world = two_rooms();
  const SimEncoder encoder(world.objects, SimEncoderOptions{});
  ExplorationOptions with;
  with.coverage.range_m = 1.0;
  with.coverage.view_distance_m = 0.9;
  ExplorationOptions without = with;
  without.coverage.enabled = false;
  const SimulatedExplorationResult a = explore(world, {1.0, 3.0, 0.0}, encoder, with);
  const SimulatedExplorationResult b = explore(world, {1.0, 3.0, 0.0}, encoder, without);
  std::printf("[ two rooms ] coverage on: %.1f%% seen, %lld viewpoints; off: %lld viewpoints\n",
              100.0 * a.seen_fraction, static_cast<long long>(a.coverage_goals),
              static_cast<long long>(b.coverage_goals));
  EXPECT_EQ(b.coverage_goals, 0);
  EXPECT_GT(a.coverage_goals, 0);
  EXPECT_GT(a.robot_time_s, b.robot_time_s);
  EXPECT_GE(a.seen_fraction, 0.8);
  EXPECT_NE(a.reason.find("no unseen place"), std::string::npos) << a.reason;
  EXPECT_NE(b.reason.find("coverage off"), std::string::npos) << b.reason;
}

TEST(CameraCoverageTest, MarksFreeCellsInRangeAndNotBehindWalls) {
  const World world = two_rooms();
  CameraCoverageOptions options;
  options.range_m = 2.0;
  CameraCoverage coverage(options);
  // At (3.5, 3) facing east: the wall at x = 4 m (door at y 1.5-2.5) hides the east room there.
  coverage.mark(world.map, 1, {3.5, 3.0, 0.0}, 0.0);
  const auto seen_at = [&](double x, double y) {
    return coverage.seen(world.map.linear_index(*world.map.world_to_cell({x, y})));
  };
  EXPECT_TRUE(seen_at(3.8, 3.0));
  EXPECT_FALSE(seen_at(4.5, 3.0));  // Behind the wall.
  EXPECT_FALSE(seen_at(3.0, 3.0));  // Behind the camera.
  EXPECT_FALSE(seen_at(1.0, 3.0));  // Out of range (and behind).
  // A map of another size starts over.
  coverage.mark(OccupancyGrid::filled(10, 10, 0.05, Pose2{}, OccupancyGrid::kFree), 1,
                {0.1, 0.25, 0.0}, 0.0);
  EXPECT_EQ(coverage.resets(), 1);
}

TEST(ExplorationControllerTest, StopsAtTheTimeLimit) {
  const World world = two_rooms();
  const SimEncoder encoder(world.objects, SimEncoderOptions{});
  ExplorationOptions options;
  options.max_robot_time_s = 5.0;
  const SimulatedExplorationResult r = explore(world, {1.0, 3.0, 0.0}, encoder, options);
  EXPECT_EQ(r.stop, ExplorationStop::kMaxRobotTime);
  EXPECT_NEAR(r.robot_time_s, 5.0, 0.1 + 1e-9);
}

TEST(ExplorationControllerTest, CancelEndsWithItsReasonAndStopsTheRobot) {
  const World world = two_rooms();
  const SimEncoder encoder(world.objects, SimEncoderOptions{});
  SimulatedRobot robot(world, {1.0, 3.0, 0.0}, mapping_robot());
  ExplorationController controller(robot, sim_view_embedding(encoder, 7), ExplorationOptions{});
  for (int i = 0; i < 30; ++i) {
    ASSERT_TRUE(controller.tick());
    robot.step();
  }
  controller.cancel("canceled by the test");
  EXPECT_FALSE(controller.tick());
  EXPECT_EQ(controller.result().stop, ExplorationStop::kCanceled);
  EXPECT_EQ(controller.result().reason, "canceled by the test");
  EXPECT_GT(controller.result().explored_m2, 0.0);
  robot.step();
  robot.step();
  EXPECT_NEAR(robot.state().v_mps, 0.0, 0.5);  // Decelerating from the stop command.
}

TEST(ExplorationControllerTest, StopOnFrameSeesTheRobotsFrames) {
  const World world = two_rooms();
  const SimEncoder encoder(world.objects, SimEncoderOptions{});
  SimulatedRobot robot(world, {1.0, 3.0, 0.0}, mapping_robot());
  ExplorationCallbacks callbacks;
  std::vector<std::uint64_t> sequences;
  callbacks.stop_on_frame = [&](const CameraFrame& frame) {
    sequences.push_back(frame.sequence);
    return sequences.size() == 10;
  };
  ExplorationController controller(robot, {}, ExplorationOptions{}, callbacks);
  const SimulatedExplorationResult r = run_exploration(controller, robot);
  EXPECT_EQ(r.stop, ExplorationStop::kStoppedByView);
  ASSERT_EQ(sequences.size(), 10u);
  for (std::size_t i = 1; i < sequences.size(); ++i) EXPECT_GT(sequences[i], sequences[i - 1]);
  EXPECT_EQ(r.nodes_offered, 0);  // No on_node: nothing embedded.
}

// With no FrameEmbedding the caller embeds: every node period's new frame is handed to
// on_frame (a service's ViewSink), on_node is never called.
TEST(ExplorationControllerTest, WithoutAnEmbeddingFramesGoToOnFrame) {
  const World world = two_rooms();
  SimulatedRobot robot(world, {1.0, 3.0, 0.0}, mapping_robot());
  ExplorationCallbacks callbacks;
  std::vector<std::uint64_t> sequences;
  callbacks.on_frame = [&](const CameraFrame& frame) { sequences.push_back(frame.sequence); };
  callbacks.on_node = [](const NodeInput&) -> bool {
    ADD_FAILURE() << "on_node called without an embedding";
    return false;
  };
  ExplorationOptions options;
  options.max_robot_time_s = 10.0;
  ExplorationController controller(robot, {}, options, callbacks);
  const SimulatedExplorationResult r = run_exploration(controller, robot);
  EXPECT_EQ(r.stop, ExplorationStop::kMaxRobotTime);
  // One frame per node period (0.1 s) of the 10 s, each new.
  EXPECT_NEAR(static_cast<double>(sequences.size()), 100.0, 2.0);
  for (std::size_t i = 1; i < sequences.size(); ++i) EXPECT_GT(sequences[i], sequences[i - 1]);
  EXPECT_EQ(r.nodes_offered, static_cast<std::int64_t>(sequences.size()));
  EXPECT_EQ(r.nodes_inserted, 0);
}

// The simulated robot whose map grows by 'margin' unknown cells on every side once its clock
// passes 'grow_after_s', as a SLAM back end that extends its map does (the origin moves too).
class GrowingMapRobot final : public Robot {
 public:
  GrowingMapRobot(SimulatedRobot& inner, double grow_after_s, int margin)
      : inner_(inner), grow_after_s_(grow_after_s), margin_(margin) {}
  RobotCapabilities capabilities() const override { return inner_.capabilities(); }
  double now_s() const override { return inner_.now_s(); }
  UnicycleState state() const override { return inner_.state(); }
  const OccupancyGrid& occupancy() const override {
    if (!grown()) return inner_.occupancy();
    if (padded_version_ != inner_.occupancy_version()) {
      const OccupancyGrid& m = inner_.occupancy();
      const double r = m.resolution();
      padded_ = OccupancyGrid::filled(
          m.width() + 2 * margin_, m.height() + 2 * margin_, r,
          Pose2{m.origin().x - margin_ * r, m.origin().y - margin_ * r, m.origin().theta},
          OccupancyGrid::kUnknown);
      for (int y = 0; y < m.height(); ++y) {
        for (int x = 0; x < m.width(); ++x)
          padded_.set_value({x + margin_, y + margin_}, m.value({x, y}));
      }
      padded_version_ = inner_.occupancy_version();
    }
    return padded_;
  }
  std::uint64_t occupancy_version() const override {
    return inner_.occupancy_version() + (grown() ? (std::uint64_t{1} << 40) : 0);
  }
  RobotObservation observe(std::string_view phrase) override { return inner_.observe(phrase); }
  std::optional<CameraFrame> latest_frame() const override { return inner_.latest_frame(); }
  void command_velocity(const UnicycleCommand& c) override { inner_.command_velocity(c); }
  void navigate_to(const Pose2& goal) override { inner_.navigate_to(goal); }
  NavigationStatus navigation_status() const override { return inner_.navigation_status(); }
  void stop() override { inner_.stop(); }

 private:
  bool grown() const { return inner_.now_s() >= grow_after_s_; }
  SimulatedRobot& inner_;
  double grow_after_s_;
  int margin_;
  mutable OccupancyGrid padded_ = OccupancyGrid::filled(1, 1, 1.0, Pose2{}, 0);
  mutable std::uint64_t padded_version_ = 0;
};

// A map that changes size mid-exploration: frontiers, coverage and the costmap follow the new
// grid, and exploration goes on to its end over the larger map.
TEST(ExplorationControllerTest, AMapThatChangesSizeMidExplorationIsFollowed) {
  const World world = two_rooms();
  SimulatedRobot inner(world, {1.0, 3.0, 0.0}, mapping_robot());
  GrowingMapRobot robot(inner, 20.0, 12);
  ExplorationOptions options;
  options.max_robot_time_s = 300.0;
  ExplorationController controller(robot, {}, options);
  while (controller.tick()) inner.step();
  const ExplorationResult& r = controller.result();
  EXPECT_TRUE(r.stop == ExplorationStop::kNoReachableFrontier ||
              r.stop == ExplorationStop::kMaxRobotTime)
      << r.reason;
  EXPECT_EQ(r.known_map.width(), kWidth + 24) << "the result holds the grown map";
  EXPECT_GT(r.explored_m2, 25.0) << "both rooms (32 m^2), after the map grew";
  EXPECT_EQ(inner.collisions(), 0);
}

TEST(ExplorationControllerTest, RejectsBadOptions) {
  const World world = two_rooms();
  SimulatedRobot robot(world, {1.0, 3.0, 0.0}, mapping_robot());
  ExplorationOptions options;
  options.node_period_s = 0.0;
  EXPECT_THROW(ExplorationController(robot, {}, options), std::invalid_argument);
  options = {};
  options.navigation.costmap.unknown_is_obstacle = false;
  EXPECT_THROW(ExplorationController(robot, {}, options), std::invalid_argument);
}

// Issue 16: exploration and navigation run over any Robot; nothing in core/nav may reach into
// the simulator.
TEST(ExplorationControllerTest, CoreNavIncludesNothingFromCoreSim) {
  const std::filesystem::path nav = std::filesystem::path(VLPG_SOURCE_DIR) / "core" / "nav";
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(nav)) {
    std::ifstream in(entry.path());
    std::string line;
    while (std::getline(in, line)) {
      EXPECT_EQ(line.find("#include \"core/sim/"), std::string::npos)
          << entry.path().filename() << ": " << line;
    }
    ++files;
  }
  EXPECT_GT(files, 10);
}

}  // namespace
}  // namespace vlpg
