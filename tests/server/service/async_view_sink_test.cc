// AsyncViewSink over a real GraphService (SQLite in a temp folder): frames are embedded on the
// worker, offered under eq. 2, chained by odometry, the newest kept when the encoder falls
// behind; and graph upkeep: a mission's views of a changed place retire its stale nodes, which
// stay retired (with the node that replaced them) across a restart.
#include "server/service/async_view_sink.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <sstream>
#include <thread>

#include "core/eval/ground_truth.h"
#include "core/sim/column_camera.h"
#include "core/sim/perturbation.h"
#include "core/sim/simulated_robot.h"
#include "db/graph_store.h"
#include "server/service/perception_wiring.h"
#include "tests/db/db_test_util.h"

namespace vlpg::server {
namespace {

const std::filesystem::path kWorld =
    std::filesystem::path(VLPG_SOURCE_DIR) / "server/worlds/two_bedroom_house";

// A unit embedding of length 'dim' along axis 'k' (views with different k are unlike).
std::vector<float> axis(int dim, int k) {
  std::vector<float> v(static_cast<std::size_t>(dim), 0.0f);
  v[static_cast<std::size_t>(k % dim)] = 1.0f;
  return v;
}

// A frame at 'pose' whose pixel value (0..255) names its embedding axis; empty with axis < 0.
CameraFrame frame_at(std::uint64_t sequence, const Pose2& pose, int axis_k) {
  CameraFrame f;
  f.sequence = sequence;
  f.stamp_s = 0.1 * static_cast<double>(sequence);
  f.camera_pose = pose;
  if (axis_k >= 0) f.bgr = cv::Mat(2, 2, CV_8UC3, cv::Scalar(axis_k, 0, 0));
  return f;
}

class AsyncViewSinkTest : public ::testing::Test {
 protected:
  void SetUp() override { open(); }
  void open() {
    graph_.reset();
    ServeOptions options;
    options.db = dir_.file("graph.sqlite");
    options.world = kWorld;
    options.explore_on_empty = false;
    graph_ = GraphService::open(options,
                                std::make_shared<http::StreamHub>(http::StreamHubOptions{}), log_);
  }
  // The frame's pixel value as its axis; blocks while 'gate_' is closed.
  FrameEmbedding embedding() {
    return [this](const CameraFrame& f) -> std::optional<std::vector<float>> {
      {
        std::unique_lock lock(mutex_);
        ++started_;
        changed_.notify_all();
        changed_.wait(lock, [this] { return open_; });
      }
      if (f.bgr.empty()) return std::nullopt;
      return axis(graph_->dim(), f.bgr.at<cv::Vec3b>(0, 0)[0]);
    };
  }
  void set_gate(bool open) {
    const std::lock_guard lock(mutex_);
    open_ = open;
    changed_.notify_all();
  }
  bool wait_started(int n) {
    std::unique_lock lock(mutex_);
    return changed_.wait_for(lock, std::chrono::seconds(5), [&] { return started_ >= n; });
  }

  vlpg::testing::TempDir dir_;
  std::ostringstream log_text_;
  http::JsonLog log_{log_text_};
  std::unique_ptr<GraphService> graph_;
  std::mutex mutex_;
  std::condition_variable changed_;
  bool open_ = true;
  int started_ = 0;
};

TEST_F(AsyncViewSinkTest, KeepsNovelViewsChainedByOdometryAndBreaksTheChainOnRequest) {
  AsyncViewSink sink(*graph_, embedding(), log_, {16});  // Room for every frame: none dropped.
  // Five new places 0.8 m apart (beyond the novelty radius), then the first place again with
  // the same view (eq. 2: redundant), then a frame without pixels.
  for (int k = 0; k < 5; ++k)
    sink.offer(frame_at(k + 1, Pose2{1.0 + 0.8 * k, 6.0, 0.0}, k), std::nullopt);
  sink.offer(frame_at(6, Pose2{1.0, 6.0, 0.0}, 0), std::nullopt);
  sink.offer(frame_at(7, Pose2{1.0, 6.0, 0.0}, -1), std::nullopt);
  sink.flush();
  ViewSinkStats stats = sink.stats();
  EXPECT_EQ(stats.offered, 7u);
  EXPECT_EQ(stats.embedded, 6u);
  EXPECT_EQ(stats.inserted, 5u);
  EXPECT_EQ(stats.failed, 1u);
  EXPECT_EQ(stats.dropped, 0u);
  EXPECT_EQ(graph_->size(), 5u);
  EXPECT_EQ(graph_->summary().edges, 4u) << "consecutive kept views are linked";

  sink.break_chain();  // Another robot connection: the next view starts a new chain.
  sink.offer(frame_at(8, Pose2{6.0, 6.0, 0.0}, 9), std::nullopt);
  sink.flush();
  EXPECT_EQ(graph_->size(), 6u);
  EXPECT_EQ(graph_->summary().edges, 4u);
}

TEST_F(AsyncViewSinkTest, ASlowEncoderDropsTheOldestWaitingFramesAndKeepsTheNewest) {
  AsyncViewSink sink(*graph_, embedding(), log_, {2});
  set_gate(false);
  sink.offer(frame_at(1, Pose2{1.0, 6.0, 0.0}, 1), std::nullopt);
  ASSERT_TRUE(wait_started(1));  // Frame 1 is in the encoder; 2..10 wait in a queue of 2.
  const auto start = std::chrono::steady_clock::now();
  for (int k = 2; k <= 10; ++k) sink.offer(frame_at(k, Pose2{0.8 * k, 6.0, 0.0}, k), std::nullopt);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 0.05)
      << "offer() must not wait for the encoder";
  set_gate(true);
  sink.flush();
  const ViewSinkStats stats = sink.stats();
  EXPECT_EQ(stats.offered, 10u);
  EXPECT_EQ(stats.dropped, 7u);  // 2..8; 9 and 10 were waiting.
  EXPECT_EQ(stats.embedded, 3u);
  const auto [nodes, total] = graph_->nodes(0, 10);
  ASSERT_EQ(total, 3u);
  EXPECT_DOUBLE_EQ(nodes.back().stamp_s, 1.0) << "the newest frame (10) was kept";
}

// The coffee table moved 5.9 m east, 1.3 m south, into the dining room (out of sight of where
// the graph saw it).
World moved_table(const World& world) {
  for (std::size_t i = 0; i < world.objects.size(); ++i) {
    if (world.objects[i].name == "coffee_table_1") return displace_object(world, i, {5.9, -1.3});
  }
  throw std::runtime_error("no coffee_table_1");
}

// A simulated robot's frame of 'world' from 'pose' (the privileged view the graph embeds).
CameraFrame view_of(const World& world, const Pose2& pose, std::uint64_t sequence) {
  SimulatedRobotOptions options;
  options.frame_pixels = false;
  CameraFrame f = *SimulatedRobot(world, pose, options).latest_frame();
  f.sequence = sequence;
  f.stamp_s = static_cast<double>(sequence);
  return f;
}

// Graph upkeep end to end: the graph saw the coffee table from three poses; the table moved. A
// mission for it stands at those poses and looks around (its views without the table), then
// finds the table at its new place (detected). With upkeep the old views are retired and the
// next query goes to the new place, and the retirement survives a restart; without it the
// next query goes back to where the table was.
void changed_place_mission(GraphService& graph, http::JsonLog& log, const World& moved) {
  AsyncViewSink sink(graph, graph.frame_embedding(7), log, {16});
  std::uint64_t sequence = 100;
  const MissionSight looking{1, "coffee table", false};
  for (const Pose2& p : {Pose2{1.4, 2.8, 0.0}, Pose2{1.5, 2.0, 0.6}, Pose2{1.5, 3.6, -0.6}}) {
    for (const double turn : {-0.3, 0.0, 0.3}) {
      sink.offer(view_of(moved, Pose2{p.x, p.y, p.theta + turn}, ++sequence), looking);
    }
  }
  const MissionSight found{1, "coffee table", true};
  for (const Pose2& p : {Pose2{7.0, 1.5, 0.0}, Pose2{7.0, 2.1, -0.3}}) {
    sink.offer(view_of(moved, p, ++sequence), found);
  }
  sink.flush();
}

TEST_F(AsyncViewSinkTest, AMissionInAChangedPlaceRetiresTheStaleViewsAndTheNextQueryGoesThere) {
  const World house = graph_->world();  // A copy: the service is reopened below.
  const World moved = moved_table(house);
  const ColumnCamera camera(moved, CameraOptions{});
  const auto shows_table_now = [&](const Pose2& pose) {
    return score_end_pose(moved, camera, pose, "coffee table").success;
  };
  for (const bool upkeep : {false, true}) {
    ServeOptions options;
    options.db = dir_.file(upkeep ? "upkeep.sqlite" : "views_only.sqlite");
    options.world = kWorld;
    options.explore_on_empty = false;
    options.retire_stale_views = upkeep;
    const auto reopen = [&] {
      graph_.reset();
      graph_ = GraphService::open(
          options, std::make_shared<http::StreamHub>(http::StreamHubOptions{}), log_);
    };
    reopen();
    {
      AsyncViewSink explore(*graph_, graph_->frame_embedding(7), log_, {16});
      std::uint64_t sequence = 0;
      for (const Pose2& p : {Pose2{1.4, 2.8, 0.0}, Pose2{1.5, 2.0, 0.6}, Pose2{1.5, 3.6, -0.6}}) {
        explore.offer(view_of(house, p, ++sequence), std::nullopt);
      }
      explore.flush();
    }
    ASSERT_EQ(graph_->size(), 3u);
    const ViewpointQueryResult before = graph_->query("coffee table", 10);
    ASSERT_FALSE(before.top_k.empty());
    EXPECT_FALSE(shows_table_now(before.top_k.front().pose));

    changed_place_mission(*graph_, log_, moved);
    // Where the next mission goes: the largest cluster's best viewpoint.
    ViewpointQueryOptions query = graph_->query_options();
    query.dbscan.min_samples = 2;  // A graph of a few views.
    const ViewpointQueryResult after = graph_->query("coffee table", query);
    ASSERT_FALSE(after.clusters.empty());
    EXPECT_EQ(shows_table_now(after.clusters.front().best.pose), upkeep) << "upkeep " << upkeep;
    if (!upkeep) continue;
    const NodeId stale = before.top_k.front().id;
    EXPECT_FALSE(graph_->node(stale)) << "the stale view left the live graph and its index";
    const std::string encoder_id = graph_->encoder_id();
    reopen();  // A restart: the retirement was committed.
    EXPECT_FALSE(graph_->node(stale));
    graph_.reset();
    GraphStore store = GraphStore::open_read_only(options.db, vlpg::testing::quiet());
    const std::optional<GraphId> id = store.find_graph("two_bedroom_house", encoder_id);
    ASSERT_TRUE(id);
    const std::optional<StoredNode> row = store.load_node(*id, stale);
    ASSERT_TRUE(row);
    EXPECT_TRUE(row->retired);
    EXPECT_TRUE(row->replaced_by);
    EXPECT_TRUE(row->retired_at_s);
  }
}

TEST_F(AsyncViewSinkTest, AnExplorationsViewsRetireNothing) {
  const World moved = moved_table(graph_->world());
  AsyncViewSink sink(*graph_, graph_->frame_embedding(7), log_, {16});
  sink.offer(view_of(graph_->world(), Pose2{1.4, 2.8, 0.0}, 1), std::nullopt);
  for (const double turn : {-0.3, 0.0, 0.3}) {
    sink.offer(view_of(moved, Pose2{1.4, 2.8, turn}, 2 + static_cast<std::uint64_t>(turn * 10 + 5)),
               std::nullopt);
  }
  sink.flush();
  EXPECT_EQ(sink.stats().inserted, graph_->size()) << "no node left the graph";
}

TEST_F(AsyncViewSinkTest, TheSimulatedGraphEmbedsASimulatedRobotsFramesFromTheirViews) {
  SimulatedRobotOptions options;
  options.frame_pixels = false;
  SimulatedRobot robot(graph_->world(), Pose2{1.5, 6.2, 0.0}, options);
  AsyncViewSink sink(*graph_, graph_->frame_embedding(7), log_);
  sink.offer(*robot.latest_frame(), std::nullopt);
  sink.offer(CameraFrame{}, std::nullopt);  // No simulated view, no pixels: nothing to embed.
  sink.flush();
  EXPECT_EQ(sink.stats().inserted, 1u);
  EXPECT_EQ(sink.stats().failed, 1u);
  EXPECT_EQ(graph_->size(), 1u);
}

}  // namespace
}  // namespace vlpg::server
