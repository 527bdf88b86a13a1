#include "server/service/graph_view_sink.h"

#include <gtest/gtest.h>

#include <memory>
#include <sstream>

#include "core/sim/simulated_robot.h"
#include "server/cli/explore_command.h"
#include "tests/db/db_test_util.h"

namespace vlpg::server {
namespace {

class GraphViewSinkTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ServeOptions options;
    options.world = std::filesystem::path(VLPG_SOURCE_DIR) / "server/worlds/two_bedroom_house";
    options.db = dir_.file("graph.sqlite");
    options.explore_on_empty = false;
    graph_ = GraphService::open(options,
                                std::make_shared<http::StreamHub>(http::StreamHubOptions{}), log_);
    SimulatedRobotOptions robot;
    robot.frame_pixels = false;
    robot_ = std::make_unique<SimulatedRobot>(
        graph_->world(), resolve_start(graph_->world().map, std::nullopt, robot.limits.radius_m),
        robot);
  }
  // Turns the robot on the spot for 'steps' control periods: new frames of new views.
  void turn(int steps) {
    robot_->command_velocity({0.0, 1.0});
    for (int i = 0; i < steps; ++i) robot_->step();
  }

  vlpg::testing::TempDir dir_;
  std::ostringstream log_text_;
  http::JsonLog log_{log_text_};
  std::unique_ptr<GraphService> graph_;
  std::unique_ptr<SimulatedRobot> robot_;
};

TEST_F(GraphViewSinkTest, KeepsNovelViewsChainedByOdometryEdges) {
  GraphViewSink sink(*graph_, graph_->frame_embedding(7), log_);
  sink.offer(*robot_->latest_frame(), std::nullopt);
  ASSERT_EQ(graph_->size(), 1u) << "the first view of an empty graph is novel";
  sink.offer(*robot_->latest_frame(), std::nullopt);  // The same frame again: not embedded twice.
  ViewSinkStats s = sink.stats();
  EXPECT_EQ(s.offered, 2u);
  EXPECT_EQ(s.embedded, 1u);
  EXPECT_EQ(s.inserted, 1u);
  for (int i = 0; i < 12; ++i) {
    turn(5);  // Half a radian a time: the views change.
    sink.offer(*robot_->latest_frame(), std::nullopt);
  }
  s = sink.stats();
  EXPECT_EQ(s.embedded, 13u);
  EXPECT_GT(s.inserted, 2u);
  EXPECT_EQ(graph_->size(), s.inserted);
  EXPECT_EQ(graph_->summary().edges, s.inserted - 1) << "consecutive kept views are linked";
}

TEST_F(GraphViewSinkTest, BreakChainStartsANewChain) {
  GraphViewSink sink(*graph_, graph_->frame_embedding(7), log_);
  sink.offer(*robot_->latest_frame(), std::nullopt);
  sink.break_chain();
  turn(30);
  sink.offer(*robot_->latest_frame(), std::nullopt);
  ASSERT_EQ(sink.stats().inserted, 2u);
  EXPECT_EQ(graph_->summary().edges, 0u);
}

TEST_F(GraphViewSinkTest, AFrameTheEncoderCannotReadIsCountedAsFailed) {
  GraphViewSink sink(*graph_, graph_->frame_embedding(7), log_);
  CameraFrame pixels_only = *robot_->latest_frame();
  pixels_only.privileged = nullptr;  // The simulated encoder reads the privileged view only.
  pixels_only.bgr = cv::Mat(48, 64, CV_8UC3, cv::Scalar(90, 90, 90));
  sink.offer(pixels_only, std::nullopt);
  const ViewSinkStats s = sink.stats();
  EXPECT_EQ(s.offered, 1u);
  EXPECT_EQ(s.failed, 1u);
  EXPECT_EQ(s.embedded, 0u);
  EXPECT_EQ(graph_->size(), 0u);
}

}  // namespace
}  // namespace vlpg::server
