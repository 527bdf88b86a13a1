#include "db/graph_store.h"

#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "core/graph/graph_error.h"
#include "db/db_error.h"
#include "db/embedding_blob.h"
#include "db/node_validation.h"
#include "db/store_file.h"
#include "db/transaction.h"

namespace vlpg {
namespace {

std::string graph_name(GraphId graph) { return "graph " + std::to_string(graph.value); }

std::string node_name(GraphId graph, NodeId node) {
  return graph_name(graph) + " node " + std::to_string(node);
}

}  // namespace

void GraphStoreOptions::validate() const {
  if (busy_timeout_ms < 0) {
    throw std::invalid_argument("GraphStoreOptions.busy_timeout_ms must be >= 0, got " +
                                std::to_string(busy_timeout_ms));
  }
  if (mmap_size_bytes < 0) {
    throw std::invalid_argument("GraphStoreOptions.mmap_size_bytes must be >= 0, got " +
                                std::to_string(mmap_size_bytes));
  }
}

GraphStore GraphStore::open(const std::filesystem::path& path, const GraphStoreOptions& options) {
  return GraphStore(std::make_unique<Database>(open_writer(path, options)));
}

GraphStore GraphStore::open_read_only(const std::filesystem::path& path,
                                      const GraphStoreOptions& options) {
  options.validate();
  DatabaseOptions db_options;
  db_options.read_only = true;
  db_options.create_if_missing = false;
  db_options.busy_timeout_ms = options.busy_timeout_ms;
  db_options.mmap_size_bytes = options.mmap_size_bytes;
  db_options.log_open = options.log_open;
  return GraphStore(std::make_unique<Database>(path, db_options));
}

std::optional<GraphId> GraphStore::find_graph(std::string_view site_name,
                                              std::string_view encoder_id) {
  Statement q = db_->prepare(
      "SELECT g.id FROM graphs g JOIN sites s ON s.id = g.site_id WHERE s.name = ?1 AND "
      "g.encoder_id = ?2");
  if (!q.bind(1, site_name).bind(2, encoder_id).step()) return std::nullopt;
  return GraphId{q.column_int64(0)};
}

void GraphStore::register_encoder(std::string_view id, int dim, std::string_view description) {
  if (dim <= 0) {
    throw DbError(DbErrorCode::kWrongDim,
                  "encoder '" + std::string(id) + "': dim must be > 0, got " + std::to_string(dim));
  }
  Transaction transaction(*db_);
  Statement insert = db_->prepare(
      "INSERT INTO encoders(id, dim, description) VALUES (?1, ?2, ?3) ON CONFLICT(id) DO NOTHING");
  insert.bind(1, id).bind(2, dim).bind(3, description).run();
  if (db_->changes() == 0) {
    Statement query = db_->prepare("SELECT dim FROM encoders WHERE id = ?1");
    query.bind(1, id).step();
    const std::int64_t registered = query.column_int64(0);
    if (registered != dim) {
      throw DbError(DbErrorCode::kWrongDim,
                    "encoder '" + std::string(id) + "' is registered with dim " +
                        std::to_string(registered) + ", not " + std::to_string(dim));
    }
  }
  transaction.commit();
}

SiteId GraphStore::ensure_site(std::string_view name) {
  Transaction transaction(*db_);
  Statement insert =
      db_->prepare("INSERT INTO sites(name) VALUES (?1) ON CONFLICT(name) DO NOTHING");
  insert.bind(1, name).run();
  Statement query = db_->prepare("SELECT id FROM sites WHERE name = ?1");
  query.bind(1, name).step();
  const SiteId site{query.column_int64(0)};
  transaction.commit();
  return site;
}

GraphId GraphStore::ensure_graph(SiteId site, std::string_view encoder_id) {
  Transaction transaction(*db_);
  Statement encoder = db_->prepare("SELECT dim FROM encoders WHERE id = ?1");
  if (!encoder.bind(1, encoder_id).step()) {
    throw DbError(DbErrorCode::kUnknownEncoder,
                  "encoder '" + std::string(encoder_id) + "' is not registered");
  }
  const std::int64_t dim = encoder.column_int64(0);
  Statement site_row = db_->prepare("SELECT 1 FROM sites WHERE id = ?1");
  if (!site_row.bind(1, site.value).step()) {
    throw DbError(DbErrorCode::kUnknownSite, "no site " + std::to_string(site.value));
  }
  Statement insert = db_->prepare(
      "INSERT INTO graphs(site_id, encoder_id, dim) VALUES (?1, ?2, ?3) "
      "ON CONFLICT(site_id, encoder_id) DO NOTHING");
  insert.bind(1, site.value).bind(2, encoder_id).bind(3, dim).run();
  Statement query = db_->prepare("SELECT id FROM graphs WHERE site_id = ?1 AND encoder_id = ?2");
  query.bind(1, site.value).bind(2, encoder_id).step();
  const GraphId graph{query.column_int64(0)};
  transaction.commit();
  return graph;
}

GraphInfo GraphStore::graph_info(GraphId graph) {
  if (const auto it = graphs_.find(graph.value); it != graphs_.end()) return it->second;
  Statement query = db_->prepare("SELECT site_id, encoder_id, dim FROM graphs WHERE id = ?1");
  if (!query.bind(1, graph.value).step()) {
    throw DbError(DbErrorCode::kUnknownGraph, "no " + graph_name(graph));
  }
  GraphInfo info{graph, SiteId{query.column_int64(0)}, query.column_text(1),
                 static_cast<int>(query.column_int64(2))};
  graphs_.emplace(graph.value, info);
  return info;
}

std::vector<GraphInfo> GraphStore::graphs_of_site(SiteId site) {
  Statement query =
      db_->prepare("SELECT id, encoder_id, dim FROM graphs WHERE site_id = ?1 ORDER BY id");
  query.bind(1, site.value);
  std::vector<GraphInfo> out;
  while (query.step()) {
    out.push_back({GraphId{query.column_int64(0)}, site, query.column_text(1),
                   static_cast<int>(query.column_int64(2))});
  }
  return out;
}

void GraphStore::insert_node(GraphId graph, const Node& node, std::span<const float> embedding) {
  const NodeWrite write{node, embedding};
  insert_nodes(graph, std::span(&write, 1));
}

void GraphStore::insert_nodes(GraphId graph, std::span<const NodeWrite> batch) {
  const GraphInfo info = graph_info(graph);
  // Everything is checked before the transaction starts, so a bad row writes nothing.
  for (const NodeWrite& write : batch) check_node(write.node, write.embedding, info.dim);
  Transaction transaction(*db_);
  insert_node_rows(info, batch);
  bump_revision(graph);
  transaction.commit();
}

void GraphStore::bump_revision(GraphId graph) {
  Statement update = db_->prepare("UPDATE graphs SET revision = revision + 1 WHERE id = ?1");
  update.bind(1, graph.value).run();
}

std::int64_t GraphStore::revision(GraphId graph) {
  graph_info(graph);
  Statement query = db_->prepare("SELECT revision FROM graphs WHERE id = ?1");
  query.bind(1, graph.value).step();
  return query.column_int64(0);
}

void GraphStore::insert_node_rows(const GraphInfo& info, std::span<const NodeWrite> batch) {
  Statement insert = db_->prepare(
      "INSERT INTO nodes(graph_id, node_id, stamp, x, y, theta, encoder_id, dim, embedding) "
      "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9) ON CONFLICT(graph_id, node_id) DO NOTHING");
  std::vector<std::byte> scratch;
  for (const NodeWrite& write : batch) {
    const Node& node = write.node;
    insert.bind(1, info.id.value).bind(2, node.id).bind(3, node.stamp_s);
    insert.bind(4, node.pose.x).bind(5, node.pose.y).bind(6, node.pose.theta);
    insert.bind(7, info.encoder_id).bind(8, info.dim);
    insert.bind_blob(9, encode_embedding(write.embedding, scratch));
    insert.run();
    if (db_->changes() == 0) {
      throw DbError(DbErrorCode::kDuplicateNode, node_name(info.id, node.id) + " already exists");
    }
    insert.reset();
  }
}

bool GraphStore::node_exists(GraphId graph, NodeId node) {
  Statement query = db_->prepare("SELECT 1 FROM nodes WHERE graph_id = ?1 AND node_id = ?2");
  return query.bind(1, graph.value).bind(2, node).step();
}

void GraphStore::insert_edge(GraphId graph, const Edge& edge) {
  insert_edges(graph, std::span<const Edge>(&edge, 1));
}

void GraphStore::insert_edges(GraphId graph, std::span<const Edge> edges) {
  graph_info(graph);
  for (const Edge& edge : edges) {
    check_finite_pose(edge.relative,
                      "edge " + std::to_string(edge.from) + " -> " + std::to_string(edge.to));
  }
  Transaction transaction(*db_);
  Statement insert = db_->prepare(
      "INSERT INTO edges(graph_id, from_id, to_id, dx, dy, dtheta) "
      "VALUES (?1, ?2, ?3, ?4, ?5, ?6)");
  for (const Edge& edge : edges) {
    for (const NodeId end : {edge.from, edge.to}) {
      if (!node_exists(graph, end)) {
        throw DbError(DbErrorCode::kUnknownNode,
                      "edge end " + node_name(graph, end) + " is unknown; nothing written");
      }
    }
    insert.bind(1, graph.value).bind(2, edge.from).bind(3, edge.to);
    insert.bind(4, edge.relative.x).bind(5, edge.relative.y).bind(6, edge.relative.theta);
    insert.run();
    insert.reset();
  }
  transaction.commit();
}

void GraphStore::update_poses(GraphId graph, std::span<const std::pair<NodeId, Pose2>> poses) {
  graph_info(graph);
  for (const auto& [node, pose] : poses) check_finite_pose(pose, node_name(graph, node));
  Transaction transaction(*db_);
  Statement update = db_->prepare(
      "UPDATE nodes SET x = ?3, y = ?4, theta = ?5 WHERE graph_id = ?1 AND node_id = ?2");
  for (const auto& [node, pose] : poses) {
    update.bind(1, graph.value).bind(2, node).bind(3, pose.x).bind(4, pose.y).bind(5, pose.theta);
    update.run();
    if (db_->changes() == 0) {
      throw DbError(DbErrorCode::kUnknownNode,
                    "pose update for unknown " + node_name(graph, node) + "; nothing changed");
    }
    update.reset();
  }
  bump_revision(graph);
  transaction.commit();
}

void GraphStore::retire_node(GraphId graph, NodeId node) {
  graph_info(graph);
  Transaction transaction(*db_);
  Statement update =
      db_->prepare("UPDATE nodes SET retired = 1 WHERE graph_id = ?1 AND node_id = ?2");
  update.bind(1, graph.value).bind(2, node).run();
  if (db_->changes() == 0) {
    throw DbError(DbErrorCode::kUnknownNode, "cannot retire unknown " + node_name(graph, node));
  }
  bump_revision(graph);
  transaction.commit();
}

void GraphStore::insert_replacing(GraphId graph, const Node& node, std::span<const float> embedding,
                                  std::span<const NodeId> stale) {
  const GraphInfo info = graph_info(graph);
  check_node(node, embedding, info.dim);
  Transaction transaction(*db_);
  const NodeWrite write{node, embedding};
  insert_node_rows(info, std::span(&write, 1));
  Statement update = db_->prepare(
      "UPDATE nodes SET retired = 1, replaced_by = ?3, retired_at = ?4 "
      "WHERE graph_id = ?1 AND node_id = ?2 AND retired = 0");
  for (const NodeId id : stale) {
    update.bind(1, graph.value).bind(2, id).bind(3, node.id).bind(4, node.stamp_s).run();
    if (db_->changes() == 0) {
      throw DbError(DbErrorCode::kUnknownNode,
                    "cannot retire " + node_name(graph, id) + ": not a live node; nothing written");
    }
    update.reset();
  }
  bump_revision(graph);
  transaction.commit();
}

void GraphStore::delete_node(GraphId graph, NodeId node) {
  graph_info(graph);
  Transaction transaction(*db_);
  Statement remove = db_->prepare("DELETE FROM nodes WHERE graph_id = ?1 AND node_id = ?2");
  remove.bind(1, graph.value).bind(2, node).run();
  if (db_->changes() == 0) {
    throw DbError(DbErrorCode::kUnknownNode, "cannot delete unknown " + node_name(graph, node));
  }
  bump_revision(graph);
  transaction.commit();
}

std::int64_t GraphStore::node_count(GraphId graph) {
  graph_info(graph);
  Statement query = db_->prepare("SELECT COUNT(*) FROM nodes WHERE graph_id = ?1 AND retired = 0");
  query.bind(1, graph.value).step();
  return query.column_int64(0);
}

std::optional<StoredNode> GraphStore::load_node(GraphId graph, NodeId node) {
  const GraphInfo info = graph_info(graph);
  Statement query = db_->prepare(
      "SELECT stamp, x, y, theta, embedding, retired, replaced_by, retired_at FROM nodes "
      "WHERE graph_id = ?1 AND node_id = ?2");
  if (!query.bind(1, graph.value).bind(2, node).step()) return std::nullopt;
  StoredNode stored;
  stored.node = {node, query.column_double(0),
                 Pose2{query.column_double(1), query.column_double(2), query.column_double(3)}};
  stored.embedding.resize(static_cast<std::size_t>(info.dim));
  decode_embedding(query.column_blob(4), stored.embedding);
  stored.retired = query.column_int64(5) != 0;
  if (!query.column_is_null(6)) stored.replaced_by = query.column_int64(6);
  if (!query.column_is_null(7)) stored.retired_at_s = query.column_double(7);
  return stored;
}

PoseGraph GraphStore::load_graph(GraphId graph, const PoseGraphOptions& options) {
  const GraphInfo info = graph_info(graph);
  if (options.encoder_id != info.encoder_id) {
    throw DbError(DbErrorCode::kEncoderMismatch,
                  graph_name(graph) + " holds encoder '" + info.encoder_id +
                      "' embeddings, options name '" + options.encoder_id + "'");
  }
  if (options.dim != info.dim) {
    throw DbError(DbErrorCode::kWrongDim, graph_name(graph) + " has dim " +
                                              std::to_string(info.dim) + ", options say " +
                                              std::to_string(options.dim));
  }
  PoseGraph loaded(options);
  loaded.reserve(static_cast<std::size_t>(node_count(graph)));
  // One pass over the primary-key index; each blob is decoded into 'row' and appended.
  Statement nodes = db_->prepare(
      "SELECT node_id, stamp, x, y, theta, embedding FROM nodes "
      "WHERE graph_id = ?1 AND retired = 0 ORDER BY node_id");
  nodes.bind(1, graph.value);
  std::vector<float> row(static_cast<std::size_t>(info.dim));
  while (nodes.step()) {
    const NodeId id = nodes.column_int64(0);
    try {
      decode_embedding(nodes.column_blob(5), row);
      const Pose2 pose{nodes.column_double(2), nodes.column_double(3), nodes.column_double(4)};
      loaded.add_node(NodeInput{nodes.column_double(1), pose, row}, id);
    } catch (const GraphError& error) {
      throw DbError(DbErrorCode::kCorruptRow, node_name(graph, id) + ": " + error.what());
    } catch (const DbError& error) {
      throw DbError(error.code(), node_name(graph, id) + ": " + error.what());
    }
  }
  Statement edges = db_->prepare(
      "SELECT e.from_id, e.to_id, e.dx, e.dy, e.dtheta FROM edges e "
      "JOIN nodes a ON a.graph_id = e.graph_id AND a.node_id = e.from_id "
      "JOIN nodes b ON b.graph_id = e.graph_id AND b.node_id = e.to_id "
      "WHERE e.graph_id = ?1 AND a.retired = 0 AND b.retired = 0 ORDER BY e.id");
  edges.bind(1, graph.value);
  while (edges.step()) {
    const Pose2 relative{edges.column_double(2), edges.column_double(3), edges.column_double(4)};
    loaded.add_edge(Edge{edges.column_int64(0), edges.column_int64(1), relative});
  }
  return loaded;
}

void GraphStore::save_map(SiteId site, std::string_view name, const OccupancyGrid& grid) {
  if (name.empty()) throw DbError(DbErrorCode::kInvalidMap, "map name is empty");
  Transaction transaction(*db_);
  Statement site_row = db_->prepare("SELECT 1 FROM sites WHERE id = ?1");
  if (!site_row.bind(1, site.value).step()) {
    throw DbError(DbErrorCode::kUnknownSite,
                  "no site " + std::to_string(site.value) + " for map '" + std::string(name) + "'");
  }
  Statement upsert = db_->prepare(
      "INSERT INTO maps(site_id, name, width, height, resolution, origin_x, origin_y, "
      "origin_yaw, cells) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9) "
      "ON CONFLICT(site_id, name) DO UPDATE SET width = excluded.width, "
      "height = excluded.height, resolution = excluded.resolution, "
      "origin_x = excluded.origin_x, origin_y = excluded.origin_y, "
      "origin_yaw = excluded.origin_yaw, cells = excluded.cells, "
      "updated_at = strftime('%Y-%m-%dT%H:%M:%fZ', 'now')");
  upsert.bind(1, site.value).bind(2, name).bind(3, grid.width()).bind(4, grid.height());
  upsert.bind(5, grid.resolution()).bind(6, grid.origin().x).bind(7, grid.origin().y);
  upsert.bind(8, grid.origin().theta).bind_blob(9, std::as_bytes(std::span(grid.data())));
  upsert.run();
  transaction.commit();
}

std::optional<OccupancyGrid> GraphStore::load_map(SiteId site, std::string_view name) {
  Statement query = db_->prepare(
      "SELECT width, height, resolution, origin_x, origin_y, origin_yaw, cells FROM maps "
      "WHERE site_id = ?1 AND name = ?2");
  if (!query.bind(1, site.value).bind(2, name).step()) return std::nullopt;
  const std::span<const std::byte> bytes = query.column_blob(6);
  std::vector<std::int8_t> cells(bytes.size());
  for (std::size_t i = 0; i < bytes.size(); ++i) cells[i] = static_cast<std::int8_t>(bytes[i]);
  try {
    return OccupancyGrid(
        static_cast<int>(query.column_int64(0)), static_cast<int>(query.column_int64(1)),
        query.column_double(2),
        Pose2{query.column_double(3), query.column_double(4), query.column_double(5)},
        std::move(cells));
  } catch (const std::invalid_argument& error) {
    throw DbError(DbErrorCode::kCorruptRow, "site " + std::to_string(site.value) + " map '" +
                                                std::string(name) + "': " + error.what());
  }
}

std::string integrity_check(const std::filesystem::path& path) {
  DatabaseOptions options;
  options.read_only = true;
  options.log_open = false;
  Database db(path, options);
  Statement check = db.prepare("PRAGMA integrity_check");
  std::string findings;
  while (check.step()) {
    if (!findings.empty()) findings += '\n';
    findings += check.column_text(0);
  }
  return findings;
}

}  // namespace vlpg
