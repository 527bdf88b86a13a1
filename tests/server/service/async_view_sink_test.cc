// AsyncViewSink over a real GraphService (SQLite in a temp folder): frames are embedded on the
// worker, offered under eq. 2, chained by odometry, the newest kept when the encoder falls
// behind; and graph upkeep: a fresh view of a changed place retires its stale nodes, which stay
// retired (with the node that replaced them) across a restart.
#include "server/service/async_view_sink.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <sstream>
#include <thread>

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
    options.retire_stale_views = true;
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
  for (int k = 0; k < 5; ++k) sink.offer(frame_at(k + 1, Pose2{1.0 + 0.8 * k, 6.0, 0.0}, k));
  sink.offer(frame_at(6, Pose2{1.0, 6.0, 0.0}, 0));
  sink.offer(frame_at(7, Pose2{1.0, 6.0, 0.0}, -1));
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
  sink.offer(frame_at(8, Pose2{6.0, 6.0, 0.0}, 9));
  sink.flush();
  EXPECT_EQ(graph_->size(), 6u);
  EXPECT_EQ(graph_->summary().edges, 4u);
}

TEST_F(AsyncViewSinkTest, ASlowEncoderDropsTheOldestWaitingFramesAndKeepsTheNewest) {
  AsyncViewSink sink(*graph_, embedding(), log_, {2});
  set_gate(false);
  sink.offer(frame_at(1, Pose2{1.0, 6.0, 0.0}, 1));
  ASSERT_TRUE(wait_started(1));  // Frame 1 is in the encoder; 2..10 wait in a queue of 2.
  const auto start = std::chrono::steady_clock::now();
  for (int k = 2; k <= 10; ++k) sink.offer(frame_at(k, Pose2{0.8 * k, 6.0, 0.0}, k));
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

TEST_F(AsyncViewSinkTest, AChangedPlaceRetiresItsStaleNodesAndTheyStayRetired) {
  const Pose2 place{2.0, 6.0, 0.5};
  NodeId stale = 0;
  NodeId fresh = 0;
  {
    AsyncViewSink sink(*graph_, embedding(), log_, {16});
    sink.offer(frame_at(1, place, 3));
    sink.offer(frame_at(2, Pose2{2.0, 6.0, 0.5 + 1.5}, 4));  // Same spot, another heading.
    sink.flush();
    ASSERT_EQ(graph_->size(), 2u);
    stale = graph_->nodes(0, 1).first[0].id;
    // The same pose, 0.1 m on, a scene unlike the stored view (an object moved): the stored
    // view of that heading is retired and the fresh one kept; the other heading stays.
    sink.offer(frame_at(3, Pose2{2.1, 6.0, 0.55}, 7));
    sink.flush();
    EXPECT_EQ(sink.stats().inserted, 3u);
  }
  EXPECT_EQ(graph_->size(), 2u);
  EXPECT_FALSE(graph_->node(stale)) << "the stale view left the live graph and its index";
  const auto [nodes, total] = graph_->nodes(0, 10);
  fresh = nodes.back().id;
  EXPECT_NEAR(nodes.back().pose.x, 2.1, 1e-9);

  open();  // A restart: the retirement was committed.
  EXPECT_EQ(graph_->size(), 2u);
  EXPECT_FALSE(graph_->node(stale));
  const std::string encoder_id = graph_->encoder_id();
  graph_.reset();
  GraphStore store = GraphStore::open_read_only(dir_.file("graph.sqlite"), vlpg::testing::quiet());
  const std::optional<GraphId> id = store.find_graph("two_bedroom_house", encoder_id);
  ASSERT_TRUE(id);
  const std::optional<StoredNode> row = store.load_node(*id, stale);
  ASSERT_TRUE(row);
  EXPECT_TRUE(row->retired);
  EXPECT_EQ(row->replaced_by, fresh);
  ASSERT_TRUE(row->retired_at_s);
  EXPECT_DOUBLE_EQ(*row->retired_at_s, 0.3);
}

TEST_F(AsyncViewSinkTest, UnchangedViewsOfThePlaceAreNotRetired) {
  AsyncViewSink sink(*graph_, embedding(), log_);
  sink.offer(frame_at(1, Pose2{2.0, 6.0, 0.5}, 3));
  sink.offer(frame_at(2, Pose2{2.1, 6.0, 0.55}, 3));  // Same scene: redundant, nothing stale.
  sink.flush();
  EXPECT_EQ(graph_->size(), 1u);
  EXPECT_EQ(sink.stats().inserted, 1u);
}

TEST_F(AsyncViewSinkTest, TheSimulatedGraphEmbedsASimulatedRobotsFramesFromTheirViews) {
  SimulatedRobotOptions options;
  options.frame_pixels = false;
  SimulatedRobot robot(graph_->world(), Pose2{1.5, 6.2, 0.0}, options);
  AsyncViewSink sink(*graph_, graph_->frame_embedding(7), log_);
  sink.offer(*robot.latest_frame());
  sink.offer(CameraFrame{});  // No simulated view, no pixels: nothing to embed.
  sink.flush();
  EXPECT_EQ(sink.stats().inserted, 1u);
  EXPECT_EQ(sink.stats().failed, 1u);
  EXPECT_EQ(graph_->size(), 1u);
}

}  // namespace
}  // namespace vlpg::server
