#ifndef VLPG_SERVER_SERVICE_GRAPH_SERVICE_H_
#define VLPG_SERVER_SERVICE_GRAPH_SERVICE_H_

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <shared_mutex>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/graph/pose_graph.h"
#include "core/graph/stale_views.h"
#include "core/graph/viewpoint_query.h"
#include "core/map/occupancy_grid.h"
#include "core/perception/detector.h"
#include "core/perception/encoder.h"
#include "core/perception/frame_embedding.h"
#include "core/sim/sim_encoder.h"
#include "core/sim/world.h"
#include "db/exploration_store.h"
#include "db/graph_store.h"
#include "db/mission_store.h"
#include "db/store_file.h"
#include "server/http/json_log.h"
#include "server/http/stream_hub.h"
#include "server/service/serve_options.h"
#include "server/service/view_sink.h"

namespace vlpg::server {

struct GraphSummary {
  std::string site;
  std::string encoder_id;
  int dim = 0;
  std::size_t nodes = 0;
  std::size_t edges = 0;
  std::uint64_t revision = 0;  // Node changes so far, persisted (the seq of the "graph" topic).
  double novelty_eps = 0.0;
};

// The query settings of the service and the CLI for top 'top_k', camera range 'fov_range_m'
// and DBSCAN ('cluster_eps', 'min_samples'), with candidates below p(object) 0.5 left out:
// with a word the encoder does not know every node's p(object) is near 0 and the top k are
// only the least bad matches ("not found in the graph"). Throws std::invalid_argument.
ViewpointQueryOptions service_query_options(int top_k, double fov_range_m, double cluster_eps,
                                            int min_samples);

// The store holds the site's graph under another encoder than the service's (exit code 2).
class EncoderMismatch : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The service's graph and map: the VLPG in memory (embedding matrix contiguous, queried
// without touching SQLite) and in the GraphStore. Every change is validated, written to SQLite
// (COMMIT) and only then applied in memory, so a failed write leaves both unchanged; writers
// are serialized, readers share a lock and never wait for a write's fsync. Each change is
// published on the stream's "graph" topic (seq = revision). Thread-safe.
class GraphService {
 public:
  // Opens the world, the encoder and the store of 'options' (an empty graph is logged to
  // 'log': serve then explores with its robot). Throws on an unusable world or store.
  static std::unique_ptr<GraphService> open(const ServeOptions& options,
                                            std::shared_ptr<http::StreamHub> hub,
                                            http::JsonLog& log);

  GraphSummary summary() const;
  std::size_t size() const { return size_.load(std::memory_order_relaxed); }
  const std::string& encoder_id() const { return encoder_id_; }
  int dim() const { return encoder_->dim(); }
  // Whether embed_image() works: with CLIP, not with the simulated encoder (it embeds what the
  // simulator knows a view holds, not pixels).
  bool embeds_images() const { return embeds_images_; }
  // The detector of the simulated robot's frames with CLIP; null with the simulated encoder.
  const std::shared_ptr<const Detector>& frame_detector() const { return frame_detector_; }
  // 'image' (8-bit BGR) embedded by the graph's encoder. Throws std::logic_error when
  // !embeds_images().
  std::vector<float> embed_image(const cv::Mat& image) const;
  // How the robot's frames become this graph's embeddings: the simulated encoder reads a
  // frame's privileged view (its noise seeded 'seed' + the frame's sequence), any other encoder
  // its pixels. Valid while this service lives.
  FrameEmbedding frame_embedding(std::uint64_t seed) const;

  // Live nodes by ascending id: 'limit' of them from 'offset', and how many there are.
  std::pair<std::vector<Node>, std::size_t> nodes(std::size_t offset, std::size_t limit) const;
  // A live node and its unit-norm embedding as held in memory; nullopt when unknown.
  std::optional<std::pair<Node, std::vector<float>>> node(NodeId id) const;

  // Inserts 'input' when paper eq. 2 (with the new-place rule) says it is novel, with an
  // odometry edge from live node 'odometry_from' when given (the robot's previous node, as
  // exploration links them). Throws GraphError for bad input (nothing changes), DbError when
  // the write fails (nothing changes, or the node without its edge when only that fails).
  InsertResult insert_node(const NodeInput& input,
                           std::optional<NodeId> odometry_from = std::nullopt);
  // A robot's view during an activity (ViewSink): as insert_node(), and graph upkeep first:
  // during a mission ('mission': its object, and whether its detector saw it in this view) the
  // live nodes the view shows to be stale for that object (stale_views()) are retired, marked
  // replaced by the view, which is then kept even when eq. 2 calls it redundant. Without a
  // mission (exploration) views are only added. Same errors as insert_node(); nothing changes
  // when the write fails.
  ViewReview insert_view(const NodeInput& input, std::optional<NodeId> odometry_from,
                         const std::optional<MissionSight>& mission = std::nullopt);
  const StaleViewOptions& stale_view_options() const { return stale_views_; }

  // All-or-nothing pose update. Throws GraphError kUnknownNode / kNonFinitePose /
  // kDuplicateNode (an id listed twice) before writing, DbError when the write fails.
  void update_poses(std::span<const std::pair<NodeId, Pose2>> poses);
  // Hard delete / soft retire (the row stays in SQLite, the node leaves the live graph).
  // False when 'id' is not a live node. DbError when the write fails.
  bool delete_node(NodeId id);
  bool retire_node(NodeId id);

  // Paper Sec. III-B for "A photo of {object}" with 'options' (clusters and noise below their
  // min_probability left out). Throws std::invalid_argument for bad options.
  ViewpointQueryResult query(const std::string& object, const ViewpointQueryOptions& options) const;
  // As above with query_options() and top 'k'.
  ViewpointQueryResult query(const std::string& object, int k) const;
  // The query settings of the service's options (top k, FOV range, DBSCAN), with candidates
  // below p(object) 0.5 left out: the one place missions and POST /api/v1/viewpoints get them.
  const ViewpointQueryOptions& query_options() const { return query_options_; }

  std::shared_ptr<const OccupancyGrid> map() const;
  // Persists 'grid' as the site's map, then uses it for queries; DbError on failure.
  void replace_map(OccupancyGrid grid);

  // wal_checkpoint(TRUNCATE); false when a reader kept it from completing.
  bool checkpoint();
  // Runs 'work' with the mission store of the file this service opened, serialized with every
  // graph write (the file has one write connection: docs/architecture.md, "Storage"). 'work' must
  // not call back into this object.
  void with_mission_store(const std::function<void(MissionStore&)>& work);
  // As with_mission_store(), with the file's exploration store.
  void with_exploration_store(const std::function<void(ExplorationStore&)>& work);
  SiteId site() const { return site_; }
  // The world the graph was built in (the simulated robot's).
  const World& world() const { return world_; }

 private:
  GraphService(const ServeOptions& options, std::shared_ptr<http::StreamHub> hub);
  // Throws EncoderMismatch when this encoder's graph is empty but the site has another
  // encoder's graph with nodes (a service must not silently start over beside it).
  void refuse_other_encoders_graph();
  NodeId allocate_node_id();  // Under store_mutex_: an id neither live nor a retired row.
  void publish(const nlohmann::json& change);  // Under store_mutex_, after a change.
  // Under store_mutex_: the odometry edge from live node 'from' to the new node 'to' at 'pose'.
  void link_odometry(std::optional<NodeId> from, NodeId to, const Pose2& pose);
  std::optional<Node> live_node(NodeId id) const;

  std::shared_ptr<http::StreamHub> hub_;
  World world_;
  std::shared_ptr<const Encoder> encoder_;
  std::shared_ptr<const Detector> frame_detector_;
  bool embeds_images_ = false;  // CLIP: camera frames can be embedded; the simulator's: no.
  std::string encoder_id_;
  std::vector<float> other_prompt_;  // "A photo of something else".
  ViewpointQueryOptions query_options_;
  StaleViewOptions stale_views_;
  // The stale-view rule of the mission whose views come in (under store_mutex_).
  struct MissionUpkeep {
    MissionUpkeep(std::int64_t id, std::shared_ptr<const OccupancyGrid> grid, const FovOptions& fov,
                  const StaleViewOptions& options)
        : mission_id(id), map(std::move(grid)), rule(*map, fov, options) {}
    std::int64_t mission_id;
    std::shared_ptr<const OccupancyGrid> map;  // Keeps the rule's map alive.
    StaleViews rule;
  };
  std::optional<MissionUpkeep> upkeep_;
  std::string site_name_;
  SiteId site_;
  GraphId graph_id_;

  GraphStore& store() { return file_->graphs(); }

  std::mutex store_mutex_;  // Serializes every use of file_; guards next_id_.
  std::optional<StoreFile> file_;
  NodeId next_id_ = 1;

  mutable std::shared_mutex graph_mutex_;  // Guards graph_, map_ and revision_.
  std::optional<PoseGraph> graph_;
  std::shared_ptr<const OccupancyGrid> map_;
  std::uint64_t revision_ = 0;
  std::atomic<std::size_t> size_{0};
};

}  // namespace vlpg::server

#endif  // VLPG_SERVER_SERVICE_GRAPH_SERVICE_H_
