#include "db/graph_store.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "db/db_error.h"
#include "tests/db/db_test_util.h"

namespace vlpg {
namespace {

using testing::embedding_for;
using testing::node_at;
using testing::TempDir;

constexpr int kDim = 16;
constexpr char kEncoder[] = "test-enc";
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

PoseGraphOptions graph_options() {
  PoseGraphOptions options;
  options.encoder_id = kEncoder;
  options.dim = kDim;
  return options;
}

// Every row of the nodes table, retired or not, counted over a separate reader connection.
std::int64_t raw_node_rows(const std::filesystem::path& path) {
  DatabaseOptions options;
  options.read_only = true;
  options.log_open = false;
  Database reader(path, options);
  Statement query = reader.prepare("SELECT COUNT(*) FROM nodes");
  query.step();
  return query.column_int64(0);
}

bool same_bits(std::span<const float> a, std::span<const float> b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size_bytes()) == 0;
}

template <typename F>
DbErrorCode code_of(F&& f) {
  try {
    f();
  } catch (const DbError& error) {
    return error.code();
  }
  ADD_FAILURE() << "no DbError thrown";
  return DbErrorCode::kIo;
}

class GraphStoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    store_.register_encoder(kEncoder, kDim, "test encoder");
    site_ = store_.ensure_site("home");
    graph_ = store_.ensure_graph(site_, kEncoder);
  }
  void insert(std::int64_t id) { store_.insert_node(graph_, node_at(id), embedding_for(id, kDim)); }

  TempDir dir_;
  std::filesystem::path path_ = dir_.file("vlpg.db");
  GraphStore store_ = GraphStore::open(path_, testing::quiet());
  SiteId site_;
  GraphId graph_;
};

TEST_F(GraphStoreTest, EnsureIsIdempotent) {
  EXPECT_EQ(store_.ensure_site("home"), site_);
  EXPECT_EQ(store_.ensure_graph(site_, kEncoder), graph_);
  store_.register_encoder(kEncoder, kDim, "again");
  EXPECT_NE(store_.ensure_site("office"), site_);
  const GraphInfo info = store_.graph_info(graph_);
  EXPECT_EQ(info.encoder_id, kEncoder);
  EXPECT_EQ(info.dim, kDim);
  EXPECT_EQ(info.site, site_);
}

TEST_F(GraphStoreTest, RoundTripsNodesAndEdgesThroughTheFile) {
  std::vector<std::vector<float>> embeddings;
  for (std::int64_t id = 1; id <= 20; ++id) embeddings.push_back(embedding_for(id, kDim));
  std::vector<NodeWrite> batch;
  for (std::int64_t id = 11; id <= 20; ++id) batch.push_back({node_at(id), embeddings[id - 1]});
  for (std::int64_t id = 1; id <= 10; ++id) insert(id);
  store_.insert_nodes(graph_, batch);
  for (std::int64_t id = 1; id < 20; ++id) {
    store_.insert_edge(graph_, Edge{id, id + 1, Pose2{0.25, -0.5, 0.001}});
  }
  store_ = GraphStore::open(path_, testing::quiet());  // Closes and reopens the file.

  EXPECT_EQ(store_.node_count(graph_), 20);
  for (std::int64_t id = 1; id <= 20; ++id) {
    const std::optional<StoredNode> stored = store_.load_node(graph_, id);
    ASSERT_TRUE(stored.has_value()) << id;
    EXPECT_TRUE(same_bits(stored->embedding, embeddings[id - 1])) << "node " << id;
    EXPECT_EQ(stored->node.pose, node_at(id).pose);
    EXPECT_EQ(stored->node.stamp_s, node_at(id).stamp_s);
    EXPECT_FALSE(stored->retired);
  }
  const PoseGraph graph = store_.load_graph(graph_, graph_options());
  ASSERT_EQ(graph.size(), 20u);
  ASSERT_EQ(graph.embeddings().rows(), 20u);
  std::vector<float> row(kDim);
  for (std::size_t i = 0; i < graph.size(); ++i) {
    const Node& node = graph.nodes()[i];
    EXPECT_EQ(node.id, static_cast<NodeId>(i + 1)) << "ascending id order";
    EXPECT_EQ(node.pose, node_at(node.id).pose);
    // The pose graph normalizes rows: compare directions.
    graph.embeddings().decode_row(*graph.row_of(node.id), row);
    const std::vector<float>& raw = embeddings[node.id - 1];
    double dot = 0.0, norm2 = 0.0;
    for (int j = 0; j < kDim; ++j) dot += double{row[j]} * raw[j], norm2 += double{raw[j]} * raw[j];
    EXPECT_NEAR(dot / std::sqrt(norm2), 1.0, 1e-5) << node.id;
  }
  ASSERT_EQ(graph.edges().size(), 19u);
  EXPECT_EQ(graph.edges()[0].from, 1);
  EXPECT_EQ(graph.edges()[0].to, 2);
  EXPECT_EQ(graph.edges()[0].relative, (Pose2{0.25, -0.5, 0.001}));
}

TEST_F(GraphStoreTest, RejectsBadRowsWithTheirCodeAndWritesNothing) {
  insert(1);
  const std::vector<float> good = embedding_for(2, kDim);
  const std::vector<float> wrong_dim = embedding_for(2, kDim + 1);
  std::vector<float> nan_embedding = good;
  nan_embedding[5] = std::numeric_limits<float>::quiet_NaN();
  std::vector<float> inf_embedding = good;
  inf_embedding[0] = std::numeric_limits<float>::infinity();
  const std::vector<float> zero(kDim, 0.0f);
  Node nan_pose = node_at(2);
  nan_pose.pose.y = kNaN;
  Node inf_stamp = node_at(2);
  inf_stamp.stamp_s = std::numeric_limits<double>::infinity();

  EXPECT_EQ(code_of([&] { store_.insert_node(graph_, node_at(2), wrong_dim); }),
            DbErrorCode::kWrongDim);
  EXPECT_EQ(code_of([&] { store_.insert_node(graph_, nan_pose, good); }),
            DbErrorCode::kNonFinitePose);
  EXPECT_EQ(code_of([&] { store_.insert_node(graph_, inf_stamp, good); }),
            DbErrorCode::kNonFinitePose);
  EXPECT_EQ(code_of([&] { store_.insert_node(graph_, node_at(2), nan_embedding); }),
            DbErrorCode::kNonFiniteEmbedding);
  EXPECT_EQ(code_of([&] { store_.insert_node(graph_, node_at(2), inf_embedding); }),
            DbErrorCode::kNonFiniteEmbedding);
  EXPECT_EQ(code_of([&] { store_.insert_node(graph_, node_at(2), zero); }),
            DbErrorCode::kZeroEmbedding);
  EXPECT_EQ(code_of([&] { store_.insert_node(graph_, node_at(1), good); }),
            DbErrorCode::kDuplicateNode);
  EXPECT_EQ(code_of([&] { store_.insert_node(GraphId{99}, node_at(2), good); }),
            DbErrorCode::kUnknownGraph);
  // A batch with one bad row writes none of its rows, good ones included.
  const std::vector<NodeWrite> batch = {
      {node_at(2), good}, {node_at(3), good}, {nan_pose, good}, {node_at(4), good}};
  EXPECT_EQ(code_of([&] { store_.insert_nodes(graph_, batch); }), DbErrorCode::kNonFinitePose);
  // A duplicate is only found while writing: the transaction rolls back the rows before it.
  const std::vector<NodeWrite> duplicate = {
      {node_at(2), good}, {node_at(3), good}, {node_at(2), good}};
  EXPECT_EQ(code_of([&] { store_.insert_nodes(graph_, duplicate); }), DbErrorCode::kDuplicateNode);

  EXPECT_EQ(store_.node_count(graph_), 1);
  EXPECT_EQ(raw_node_rows(path_), 1);
  EXPECT_FALSE(store_.load_node(graph_, 2).has_value());
}

TEST_F(GraphStoreTest, MessagesNameTheOffendingValues) {
  try {
    store_.insert_node(graph_, node_at(7), embedding_for(7, 3));
    FAIL();
  } catch (const DbError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("node 7"), std::string::npos) << message;
    EXPECT_NE(message.find("3 values"), std::string::npos) << message;
    EXPECT_NE(message.find("16"), std::string::npos) << message;
  }
}

TEST_F(GraphStoreTest, UnknownEncoderAndSiteAreRefused) {
  EXPECT_EQ(code_of([&] { store_.ensure_graph(site_, "never-registered"); }),
            DbErrorCode::kUnknownEncoder);
  EXPECT_EQ(code_of([&] { store_.ensure_graph(SiteId{42}, kEncoder); }), DbErrorCode::kUnknownSite);
  EXPECT_EQ(code_of([&] { store_.register_encoder(kEncoder, kDim * 2, "other"); }),
            DbErrorCode::kWrongDim);
  EXPECT_EQ(code_of([&] { store_.register_encoder("bad", 0, ""); }), DbErrorCode::kWrongDim);
  PoseGraphOptions other = graph_options();
  other.encoder_id = "other-enc";
  EXPECT_EQ(code_of([&] { store_.load_graph(graph_, other); }), DbErrorCode::kEncoderMismatch);
  other = graph_options();
  other.dim = 8;
  EXPECT_EQ(code_of([&] { store_.load_graph(graph_, other); }), DbErrorCode::kWrongDim);
}

TEST_F(GraphStoreTest, UpdatePosesIsAllOrNothing) {
  for (std::int64_t id = 1; id <= 3; ++id) insert(id);
  const std::vector<std::pair<NodeId, Pose2>> bad = {
      {1, Pose2{9, 9, 0.5}}, {2, Pose2{8, 8, 0.5}}, {77, Pose2{7, 7, 0.5}}};
  EXPECT_EQ(code_of([&] { store_.update_poses(graph_, bad); }), DbErrorCode::kUnknownNode);
  const std::vector<std::pair<NodeId, Pose2>> nan = {{1, Pose2{9, 9, 0.5}}, {2, Pose2{kNaN, 8, 0}}};
  EXPECT_EQ(code_of([&] { store_.update_poses(graph_, nan); }), DbErrorCode::kNonFinitePose);
  for (std::int64_t id = 1; id <= 3; ++id) {
    EXPECT_EQ(store_.load_node(graph_, id)->node.pose, node_at(id).pose) << id;
  }
  const std::vector<std::pair<NodeId, Pose2>> good = {{1, Pose2{9, 9, 0.5}}, {3, Pose2{7, 7, 1}}};
  store_.update_poses(graph_, good);
  store_ = GraphStore::open(path_, testing::quiet());
  EXPECT_EQ(store_.load_node(graph_, 1)->node.pose, (Pose2{9, 9, 0.5}));
  EXPECT_EQ(store_.load_node(graph_, 2)->node.pose, node_at(2).pose);
  EXPECT_EQ(store_.load_node(graph_, 3)->node.pose, (Pose2{7, 7, 1}));
}

TEST_F(GraphStoreTest, EdgesNeedBothEnds) {
  insert(1);
  EXPECT_EQ(code_of([&] {
              store_.insert_edge(graph_, Edge{1, 5, Pose2{}});
            }),
            DbErrorCode::kUnknownNode);
  insert(2);
  EXPECT_EQ(code_of([&] {
              store_.insert_edge(graph_, Edge{1, 2, Pose2{kNaN, 0, 0}});
            }),
            DbErrorCode::kNonFinitePose);
  store_.insert_edge(graph_, Edge{1, 2, Pose2{1, 0, 0}});
  EXPECT_EQ(store_.load_graph(graph_, graph_options()).edges().size(), 1u);
}

TEST_F(GraphStoreTest, RetireKeepsTheRowDeleteRemovesItAndItsEdges) {
  for (std::int64_t id = 1; id <= 4; ++id) insert(id);
  for (std::int64_t id = 1; id < 4; ++id) store_.insert_edge(graph_, Edge{id, id + 1, Pose2{}});

  store_.retire_node(graph_, 2);
  EXPECT_EQ(store_.node_count(graph_), 3);
  EXPECT_EQ(raw_node_rows(path_), 4);
  ASSERT_TRUE(store_.load_node(graph_, 2).has_value());
  EXPECT_TRUE(store_.load_node(graph_, 2)->retired);
  const PoseGraph retired = store_.load_graph(graph_, graph_options());
  EXPECT_EQ(retired.size(), 3u);
  EXPECT_FALSE(retired.row_of(2).has_value());
  ASSERT_EQ(retired.edges().size(), 1u) << "edges touching a retired node are not loaded";
  EXPECT_EQ(retired.edges()[0].from, 3);

  store_.delete_node(graph_, 3);
  EXPECT_EQ(store_.node_count(graph_), 2);
  EXPECT_EQ(raw_node_rows(path_), 3);
  EXPECT_FALSE(store_.load_node(graph_, 3).has_value());
  const PoseGraph deleted = store_.load_graph(graph_, graph_options());
  EXPECT_EQ(deleted.size(), 2u);
  EXPECT_TRUE(deleted.edges().empty());
  DatabaseOptions reader_options;
  reader_options.read_only = true;
  reader_options.log_open = false;
  Database reader(path_, reader_options);
  Statement edges = reader.prepare("SELECT COUNT(*) FROM edges");
  edges.step();
  EXPECT_EQ(edges.column_int64(0), 1) << "only 1->2 remains; 2->3 and 3->4 cascaded";

  EXPECT_EQ(code_of([&] { store_.retire_node(graph_, 99); }), DbErrorCode::kUnknownNode);
  EXPECT_EQ(code_of([&] { store_.delete_node(graph_, 3); }), DbErrorCode::kUnknownNode);
}

TEST_F(GraphStoreTest, EveryChangeBumpsTheRevisionWhichSurvivesAReopen) {
  EXPECT_EQ(store_.revision(graph_), 0);
  insert(1);
  insert(2);
  insert(3);
  EXPECT_EQ(store_.revision(graph_), 3);
  const std::pair<NodeId, Pose2> moved{1, Pose2{1.0, 2.0, 0.0}};
  store_.update_poses(graph_, std::span(&moved, 1));
  store_.retire_node(graph_, 2);
  store_.delete_node(graph_, 3);
  EXPECT_EQ(store_.revision(graph_), 6);
  // A change that fails changes nothing, its revision included.
  EXPECT_EQ(code_of([&] { store_.delete_node(graph_, 3); }), DbErrorCode::kUnknownNode);
  EXPECT_EQ(code_of([&] { insert(1); }), DbErrorCode::kDuplicateNode);
  EXPECT_EQ(store_.revision(graph_), 6);
  // Another graph of the site counts its own.
  store_.register_encoder("other", kDim, "another encoder");
  const GraphId other = store_.ensure_graph(site_, "other");
  EXPECT_EQ(store_.revision(other), 0);
  EXPECT_EQ(store_.graphs_of_site(site_).size(), 2u);
  GraphStore reopened = GraphStore::open(dir_.file("vlpg.db"), testing::quiet());
  EXPECT_EQ(reopened.revision(graph_), 6);
}

TEST_F(GraphStoreTest, MapsRoundTripAndReplace) {
  std::vector<std::int8_t> cells(7 * 5);
  for (std::size_t i = 0; i < cells.size(); ++i) {
    cells[i] = static_cast<std::int8_t>(static_cast<int>(i * 7 % 102) - 1);  // -1..100.
  }
  const OccupancyGrid grid(7, 5, 0.05, Pose2{-1.5, 2.25, 0.125}, cells);
  EXPECT_FALSE(store_.load_map(site_, "floor").has_value());
  store_.save_map(site_, "floor", grid);
  store_ = GraphStore::open(path_, testing::quiet());
  std::optional<OccupancyGrid> loaded = store_.load_map(site_, "floor");
  ASSERT_TRUE(loaded.has_value());
  EXPECT_EQ(*loaded, grid);

  const OccupancyGrid smaller = OccupancyGrid::filled(2, 3, 0.1, Pose2{}, OccupancyGrid::kOccupied);
  store_.save_map(site_, "floor", smaller);
  loaded = store_.load_map(site_, "floor");
  ASSERT_TRUE(loaded.has_value());
  EXPECT_EQ(*loaded, smaller);
  EXPECT_FALSE(store_.load_map(store_.ensure_site("office"), "floor").has_value());
  EXPECT_EQ(code_of([&] { store_.save_map(SiteId{99}, "floor", grid); }),
            DbErrorCode::kUnknownSite);
}

TEST_F(GraphStoreTest, IntegrityCheckAndCheckpoint) {
  for (std::int64_t id = 1; id <= 50; ++id) insert(id);
  EXPECT_EQ(integrity_check(path_), "ok");
  EXPECT_TRUE(store_.checkpoint());
  std::error_code ignored;
  EXPECT_EQ(std::filesystem::file_size(dir_.file("vlpg.db-wal"), ignored), 0u)
      << "TRUNCATE empties the WAL";
  EXPECT_EQ(store_.node_count(graph_), 50);
}

}  // namespace
}  // namespace vlpg
