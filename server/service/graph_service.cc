#include "server/service/graph_service.h"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <unordered_set>

#include "core/graph/graph_error.h"
#include "core/perception/clip/clip_encoder.h"
#include "core/perception/clip_frame_detector.h"
#include "core/perception/query_prompt.h"
#include "core/sim/sim_frame_embedding.h"
#include "server/api/pose_json.h"
#include "server/cli/perception_options.h"
#include "server/world/world_json.h"

namespace vlpg::server {
namespace {

constexpr char kSimEncoderDescription[] =
    "simulated concept encoder (stand-in for CLIP, docs/architecture.md)";
constexpr char kClipEncoderDescription[] = "CLIP (openai/CLIP weights, C++ forward pass on Eigen)";
constexpr char kMapName[] = "map";
constexpr double kMinCandidateProbability = 0.5;  // See service_query_options().

// The site of a world folder: its name, as `vlpg-nav explore` names it.
std::string site_name(const std::filesystem::path& world_dir) {
  std::filesystem::path p = std::filesystem::absolute(world_dir).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p.filename().string();
}

std::shared_ptr<const Encoder> make_encoder(const ServeOptions& options, const World& world) {
  if (options.perception == "clip") {
    ClipEncoderOptions clip;
    clip.weights = clip_weights_or_shipped(options.clip_weights);
    clip.vocab = clip_vocab_or_shipped(options.clip_vocab);
    clip.model.num_threads = options.clip_threads;
    clip.model.text_heads = options.clip_text_heads;
    return std::make_shared<const ClipEncoder>(clip);
  }
  return std::make_shared<const SimEncoder>(world.objects, SimEncoderOptions{});
}

// MaskCLIP boxes on the simulated robot's frames with CLIP, as `vlpg-nav eval --perception clip`
// detects; null with the simulated encoder (the robot's own detector reads its views).
std::shared_ptr<const Detector> make_frame_detector(const std::shared_ptr<const Encoder>& encoder) {
  auto clip = std::dynamic_pointer_cast<const ClipEncoder>(encoder);
  if (!clip) return nullptr;
  ClipDetectorOptions options;
  options.min_peak_similarity = PerceptionOptions{}.clip_min_peak_similarity;
  return std::make_shared<const ClipFrameDetector>(std::move(clip), options);
}

}  // namespace

ViewpointQueryOptions service_query_options(int top_k, double fov_range_m, double cluster_eps,
                                            int min_samples) {
  ViewpointQueryOptions q;
  q.top_k = top_k;
  q.fov.max_range_m = fov_range_m;
  q.dbscan = {cluster_eps, min_samples};
  q.min_probability = kMinCandidateProbability;
  q.validate();
  return q;
}

GraphService::GraphService(const ServeOptions& options, std::shared_ptr<http::StreamHub> hub)
    : hub_(std::move(hub)),
      world_(load_world(options.world)),
      encoder_(make_encoder(options, world_)),
      frame_detector_(make_frame_detector(encoder_)),
      embeds_images_(options.perception == "clip"),
      encoder_id_(encoder_->id()),
      other_prompt_(encoder_->encode_text(other_prompt())),
      query_options_(service_query_options(options.top_k, options.fov_range_m, options.cluster_eps,
                                           options.min_samples)),
      site_name_(site_name(options.world)) {}

std::unique_ptr<GraphService> GraphService::open(const ServeOptions& options,
                                                 std::shared_ptr<http::StreamHub> hub,
                                                 http::JsonLog& log) {
  std::unique_ptr<GraphService> s(new GraphService(options, std::move(hub)));
  const auto open_store = [&] {
    GraphStoreOptions store_options;
    store_options.log_open = false;  // The "starting" log line names the SQLite version.
    s->file_.emplace(options.db, store_options);
    s->store().register_encoder(
        s->encoder_id_, s->encoder_->dim(),
        s->embeds_images_ ? kClipEncoderDescription : kSimEncoderDescription);
    s->site_ = s->store().ensure_site(s->site_name_);
    s->graph_id_ = s->store().ensure_graph(s->site_, s->encoder_id_);
  };
  open_store();
  s->refuse_other_encoders_graph();
  if (s->store().node_count(s->graph_id_) == 0) {
    log.info("graph is empty", {{"world", options.world.string()}, {"db", options.db.string()}});
  }
  std::optional<OccupancyGrid> stored_map = s->store().load_map(s->site_, kMapName);
  if (!stored_map) {
    s->store().save_map(s->site_, kMapName, s->world_.map);
    stored_map = s->world_.map;
  }
  s->map_ = std::make_shared<const OccupancyGrid>(std::move(*stored_map));
  PoseGraphOptions graph_options;
  graph_options.encoder_id = s->encoder_id_;
  graph_options.dim = s->encoder_->dim();
  graph_options.novelty_eps = options.novelty_eps;
  s->stale_views_.enabled = options.retire_stale_views;
  s->stale_views_.validate();
  s->graph_.emplace(s->store().load_graph(s->graph_id_, graph_options));
  for (const Node& n : s->graph_->nodes()) s->next_id_ = std::max(s->next_id_, n.id + 1);
  s->revision_ = static_cast<std::uint64_t>(s->store().revision(s->graph_id_));
  s->size_ = s->graph_->size();
  return s;
}

void GraphService::refuse_other_encoders_graph() {
  if (store().node_count(graph_id_) > 0) return;
  for (const GraphInfo& other : store().graphs_of_site(site_)) {
    if (other.encoder_id == encoder_id_) continue;
    const std::int64_t nodes = store().node_count(other.id);
    if (nodes == 0) continue;
    throw EncoderMismatch(file_->path().string() + " holds the graph of site '" + site_name_ +
                          "' built with encoder '" + other.encoder_id + "' (" +
                          std::to_string(nodes) + " nodes); this service embeds with '" +
                          encoder_id_ +
                          "', which cannot query it. Run with that encoder, or use another --db");
  }
}

std::vector<float> GraphService::embed_image(const cv::Mat& image) const {
  if (!embeds_images_) {
    throw std::logic_error(
        "the simulated encoder cannot embed camera frames (use --perception clip)");
  }
  return encoder_->encode_image(image);
}

FrameEmbedding GraphService::frame_embedding(std::uint64_t seed) const {
  if (const auto* sim = dynamic_cast<const SimEncoder*>(encoder_.get())) {
    return sim_view_embedding(*sim, seed);
  }
  return pixel_embedding(*encoder_);
}

GraphSummary GraphService::summary() const {
  const std::shared_lock lock(graph_mutex_);
  return {site_name_,
          encoder_id_,
          encoder_->dim(),
          graph_->size(),
          graph_->edges().size(),
          revision_,
          graph_->options().novelty_eps};
}

std::pair<std::vector<Node>, std::size_t> GraphService::nodes(std::size_t offset,
                                                              std::size_t limit) const {
  std::vector<Node> all;
  {
    const std::shared_lock lock(graph_mutex_);
    all = graph_->nodes();
  }
  std::sort(all.begin(), all.end(), [](const Node& a, const Node& b) { return a.id < b.id; });
  const std::size_t total = all.size();
  const std::size_t begin = std::min(offset, total);
  const std::size_t end = begin + std::min(limit, total - begin);
  return {std::vector<Node>(all.begin() + static_cast<std::ptrdiff_t>(begin),
                            all.begin() + static_cast<std::ptrdiff_t>(end)),
          total};
}

std::optional<std::pair<Node, std::vector<float>>> GraphService::node(NodeId id) const {
  const std::shared_lock lock(graph_mutex_);
  const std::optional<std::size_t> row = graph_->row_of(id);
  if (!row) return std::nullopt;
  std::vector<float> embedding(static_cast<std::size_t>(encoder_->dim()));
  graph_->embeddings().decode_row(*row, embedding);
  return std::make_pair(graph_->nodes()[*row], std::move(embedding));
}

std::optional<Node> GraphService::live_node(NodeId id) const {
  const std::shared_lock lock(graph_mutex_);
  const std::optional<std::size_t> row = graph_->row_of(id);
  if (!row) return std::nullopt;
  return graph_->nodes()[*row];
}

NodeId GraphService::allocate_node_id() {
  NodeId id = next_id_;
  // Retired rows stay in SQLite with their ids; never reuse one.
  while (store().load_node(graph_id_, id)) ++id;
  return id;
}

void GraphService::publish(const nlohmann::json& change) {
  std::uint64_t revision = 0;
  {
    const std::shared_lock lock(graph_mutex_);
    revision = revision_;
  }
  hub_->publish(http::StreamTopic::kGraph, revision, change);
}

InsertResult GraphService::insert_node(const NodeInput& input,
                                       std::optional<NodeId> odometry_from) {
  const std::lock_guard write(store_mutex_);
  InsertResult result;
  {
    const std::shared_lock lock(graph_mutex_);
    result = graph_->test_novelty(input);  // Validates; throws GraphError.
  }
  if (!result.inserted()) return result;
  const NodeId id = allocate_node_id();
  const Node node{id, input.stamp_s, input.pose};
  store().insert_node(graph_id_, node, input.embedding);  // Committed before memory changes.
  {
    const std::unique_lock lock(graph_mutex_);
    graph_->add_node(input, id);
    ++revision_;
    size_ = graph_->size();
  }
  next_id_ = id + 1;
  result.id = id;
  link_odometry(odometry_from, id, input.pose);
  publish(
      {{"op", "insert"}, {"id", id}, {"pose", pose_json(input.pose)}, {"stamp", input.stamp_s}});
  return result;
}

void GraphService::link_odometry(std::optional<NodeId> from_id, NodeId to, const Pose2& pose) {
  const std::optional<Node> from = from_id ? live_node(*from_id) : std::nullopt;
  if (!from) return;
  const Edge edge{from->id, to, from->pose.inverse().compose(pose)};
  store().insert_edge(graph_id_, edge);
  const std::unique_lock lock(graph_mutex_);
  graph_->add_edge(edge);
}

ViewReview GraphService::insert_view(const NodeInput& input, std::optional<NodeId> odometry_from,
                                     const std::optional<MissionSight>& mission) {
  std::vector<float> object_prompt;  // Encoded before the lock: CLIP's text tower is not free.
  if (mission && stale_views_.enabled) {
    object_prompt = encoder_->encode_text(vlpg::object_prompt(mission->object));
  }
  const std::lock_guard write(store_mutex_);
  ViewReview view;
  {
    const std::shared_lock lock(graph_mutex_);
    StaleViews* rule = nullptr;
    if (!object_prompt.empty()) {
      // One mission's views build up what it saw without its object; a new mission (or map)
      // starts over.
      if (!upkeep_ || upkeep_->mission_id != mission->mission_id || upkeep_->map != map_) {
        upkeep_.reset();
        upkeep_.emplace(mission->mission_id, map_, query_options_.fov, stale_views_);
      }
      rule = &upkeep_->rule;
    }
    const MissionView seen{{encoder_id_, object_prompt, other_prompt_},
                           query_options_.logit_scale,
                           mission && mission->object_detected};
    view = review_view(*graph_, input, rule, rule != nullptr ? &seen : nullptr);
  }
  if (!view.insert.inserted()) return view;
  const NodeId id = allocate_node_id();
  const Node node{id, input.stamp_s, input.pose};
  store().insert_replacing(graph_id_, node, input.embedding, view.retired);
  {
    const std::unique_lock lock(graph_mutex_);
    graph_->add_node(input, id);
    for (const NodeId stale : view.retired) graph_->remove_node(stale);
    ++revision_;
    size_ = graph_->size();
  }
  next_id_ = id + 1;
  view.insert.id = id;
  // The chain goes on from the robot's previous view, unless that was one of the stale ones.
  link_odometry(odometry_from, id, input.pose);
  publish(
      {{"op", "insert"}, {"id", id}, {"pose", pose_json(input.pose)}, {"stamp", input.stamp_s}});
  for (const NodeId stale : view.retired) {
    publish({{"op", "retire"}, {"id", stale}, {"replaced_by", id}});
  }
  return view;
}

void GraphService::update_poses(std::span<const std::pair<NodeId, Pose2>> poses) {
  const std::lock_guard write(store_mutex_);
  {
    const std::shared_lock lock(graph_mutex_);
    std::unordered_set<NodeId> seen;
    for (const auto& [id, pose] : poses) {
      if (!graph_->row_of(id)) {
        throw GraphError(GraphErrorCode::kUnknownNode, "no live node " + std::to_string(id));
      }
      if (!pose.is_finite()) {
        throw GraphError(GraphErrorCode::kNonFinitePose,
                         "pose of node " + std::to_string(id) + " is not finite");
      }
      if (!seen.insert(id).second) {
        throw GraphError(GraphErrorCode::kDuplicateNode,
                         "node " + std::to_string(id) + " is listed twice");
      }
    }
  }
  store().update_poses(graph_id_, poses);
  {
    const std::unique_lock lock(graph_mutex_);
    graph_->update_poses(poses);
    ++revision_;
  }
  nlohmann::json ids = nlohmann::json::array();
  for (const auto& [id, pose] : poses) ids.push_back(id);
  publish({{"op", "poses"}, {"ids", ids}});
}

bool GraphService::delete_node(NodeId id) {
  const std::lock_guard write(store_mutex_);
  if (!live_node(id)) return false;
  store().delete_node(graph_id_, id);
  {
    const std::unique_lock lock(graph_mutex_);
    graph_->remove_node(id);
    ++revision_;
    size_ = graph_->size();
  }
  publish({{"op", "delete"}, {"id", id}});
  return true;
}

bool GraphService::retire_node(NodeId id) {
  const std::lock_guard write(store_mutex_);
  if (!live_node(id)) return false;
  store().retire_node(graph_id_, id);
  {
    const std::unique_lock lock(graph_mutex_);
    graph_->remove_node(id);
    ++revision_;
    size_ = graph_->size();
  }
  publish({{"op", "retire"}, {"id", id}});
  return true;
}

ViewpointQueryResult GraphService::query(const std::string& object, int k) const {
  ViewpointQueryOptions options = query_options_;
  options.top_k = k;
  return query(object, options);
}

ViewpointQueryResult GraphService::query(const std::string& object,
                                         const ViewpointQueryOptions& options) const {
  const std::vector<float> prompt = encoder_->encode_text(object_prompt(object));
  const std::shared_lock lock(graph_mutex_);
  // Cheap to build (scratch sized to the map); one per request keeps queries concurrent.
  ViewpointQuery query(*map_, options);
  return query.run(*graph_, {encoder_id_, prompt, other_prompt_});
}

std::shared_ptr<const OccupancyGrid> GraphService::map() const {
  const std::shared_lock lock(graph_mutex_);
  return map_;
}

void GraphService::replace_map(OccupancyGrid grid) {
  const std::lock_guard write(store_mutex_);
  store().save_map(site_, kMapName, grid);
  auto next = std::make_shared<const OccupancyGrid>(std::move(grid));
  const std::unique_lock lock(graph_mutex_);
  map_ = std::move(next);
}

bool GraphService::checkpoint() {
  const std::lock_guard write(store_mutex_);
  return file_->checkpoint();
}

void GraphService::with_mission_store(const std::function<void(MissionStore&)>& work) {
  const std::lock_guard write(store_mutex_);
  work(file_->missions());
}

void GraphService::with_exploration_store(const std::function<void(ExplorationStore&)>& work) {
  const std::lock_guard write(store_mutex_);
  work(file_->explorations());
}

}  // namespace vlpg::server
