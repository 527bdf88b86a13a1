#ifndef VLPG_DB_GRAPH_STORE_H_
#define VLPG_DB_GRAPH_STORE_H_

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/graph/pose_graph.h"
#include "core/map/occupancy_grid.h"
#include "db/database.h"
#include "db/store_types.h"

namespace vlpg {

struct GraphStoreOptions {
  // Milliseconds a write waits for a reader's lock before failing with kIo (>= 0).
  int busy_timeout_ms = 5000;
  // Bytes of the file read through mmap rather than pread (0 = off, >= 0); see DatabaseOptions.
  std::int64_t mmap_size_bytes = 256LL << 20;
  // Log the path and sqlite3_libversion() to std::clog at open (whether the WAL-reset bug of
  // SQLite < 3.51.3 applies depends on it; docs/architecture.md, "Storage").
  bool log_open = true;

  // Throws std::invalid_argument naming the field when a value is out of range.
  void validate() const;
};

// The visual-language pose graphs and maps of every site, persisted in one SQLite file, over
// the file's only writer connection: every write and checkpoint goes through it (the SQLite
// 3.40.1 WAL caveat, docs/architecture.md "Storage"). A file that holds missions too is opened once
// as a StoreFile, which hands this store out; open() is for tools that need the graphs only. Each
// write method validates before writing, runs in one transaction and returns only after COMMIT, so
// a returned write survives a kill -9 or power loss, and a throwing one (DbError) changed nothing.
// Not thread-safe.
class GraphStore {
 public:
  // Creates the file and its folders when missing and migrates the schema; the store owns its
  // connection.
  static GraphStore open(const std::filesystem::path& path, const GraphStoreOptions& options = {});
  // Over 'writer', the migrated write connection of a StoreFile, which must outlive this.
  explicit GraphStore(Database& writer) : db_(&writer) {}
  // A reader of an existing file, for tools that only query (no writer is opened, nothing is
  // created or migrated): only the load and lookup methods work. DbError kIo when 'path' does
  // not exist or cannot be read.
  static GraphStore open_read_only(const std::filesystem::path& path,
                                   const GraphStoreOptions& options = {});

  const std::filesystem::path& path() const { return db_->path(); }

  // Registers embedding space 'id' of length 'dim'; a no-op when already registered with
  // 'dim'. kWrongDim when 'dim' <= 0 or 'id' is registered with another dim.
  void register_encoder(std::string_view id, int dim, std::string_view description);
  SiteId ensure_site(std::string_view name);
  // The graph of 'site' in 'encoder_id''s space, created on first use.
  // kUnknownSite, kUnknownEncoder.
  GraphId ensure_graph(SiteId site, std::string_view encoder_id);
  GraphInfo graph_info(GraphId graph);  // kUnknownGraph.
  // The graph of site 'site_name' in 'encoder_id''s space, if the file has one (reads only).
  std::optional<GraphId> find_graph(std::string_view site_name, std::string_view encoder_id);
  // Every graph of 'site' (one per encoder), by id.
  std::vector<GraphInfo> graphs_of_site(SiteId site);

  // kUnknownGraph, kWrongDim, kNonFinitePose, kNonFiniteEmbedding, kZeroEmbedding,
  // kDuplicateNode. 'embedding' is stored exactly as given (not normalized).
  void insert_node(GraphId graph, const Node& node, std::span<const float> embedding);
  // All of 'batch' in one transaction, or none of it (same errors as insert_node).
  void insert_nodes(GraphId graph, std::span<const NodeWrite> batch);
  // kUnknownNode when an end is missing, kNonFinitePose.
  void insert_edge(GraphId graph, const Edge& edge);
  // Inserts 'edges' in one transaction, all or nothing.
  void insert_edges(GraphId graph, std::span<const Edge> edges);
  // All-or-nothing: kUnknownNode or kNonFinitePose leave every pose unchanged.
  void update_poses(GraphId graph, std::span<const std::pair<NodeId, Pose2>> poses);
  // Inserts 'node' and retires the live nodes 'stale' it replaces (each marked replaced_by
  // node.id, retired_at node.stamp_s), in one transaction: same errors as insert_node, and
  // kUnknownNode when a stale node is not a live node (nothing written).
  void insert_replacing(GraphId graph, const Node& node, std::span<const float> embedding,
                        std::span<const NodeId> stale);
  // Soft delete: the row stays, load_graph() skips it and its edges. kUnknownNode.
  void retire_node(GraphId graph, NodeId node);
  // Hard delete of the row and (cascade) its edges. kUnknownNode.
  void delete_node(GraphId graph, NodeId node);

  // Changes of the graph's nodes so far (inserts, pose updates, retirements, deletions), kept
  // in the same transaction as each change; it survives restarts.
  std::int64_t revision(GraphId graph);

  // Nodes load_graph() would return (retired ones excluded).
  std::int64_t node_count(GraphId graph);
  // The node exactly as stored, retired or not; nullopt when absent.
  std::optional<StoredNode> load_node(GraphId graph, NodeId node);
  // Rebuilds the graph's live nodes (by ascending id, with their stored ids) and the edges
  // between them. 'options' must name the graph's encoder (kEncoderMismatch) and dim
  // (kWrongDim); kCorruptRow when a stored row cannot be loaded.
  PoseGraph load_graph(GraphId graph, const PoseGraphOptions& options);

  // Creates or replaces map 'name' of 'site'. kUnknownSite, kInvalidMap.
  void save_map(SiteId site, std::string_view name, const OccupancyGrid& grid);
  std::optional<OccupancyGrid> load_map(SiteId site, std::string_view name);

  // wal_checkpoint(TRUNCATE) on the writer; false when a reader kept it from completing.
  bool checkpoint() { return db_->checkpoint(); }

 private:
  explicit GraphStore(std::unique_ptr<Database> owned)
      : owned_(std::move(owned)), db_(owned_.get()) {}
  void insert_node_rows(const GraphInfo& info, std::span<const NodeWrite> batch);
  void bump_revision(GraphId graph);  // Inside the caller's transaction.
  bool node_exists(GraphId graph, NodeId node);

  std::unique_ptr<Database> owned_;  // open()'s connection; null over a StoreFile's.
  Database* db_;                     // Never null.
  std::unordered_map<std::int64_t, GraphInfo> graphs_;  // Graph rows are never changed.
};

// Runs PRAGMA integrity_check on the file at 'path' over a read-only connection; returns
// "ok" when it passes, otherwise SQLite's findings, one per line.
std::string integrity_check(const std::filesystem::path& path);

}  // namespace vlpg

#endif  // VLPG_DB_GRAPH_STORE_H_
