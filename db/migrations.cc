#include "db/migrations.h"

#include <array>
#include <string>

#include "db/db_error.h"
#include "db/transaction.h"

namespace vlpg {
namespace {

// Schema v1: the visual-language pose graph and maps. Nodes repeat their graph's encoder_id and
// dim, and a composite foreign key keeps them equal to the graph's, so a row always says which
// space its blob is in.
constexpr std::string_view kSchemaV1 = R"sql(
CREATE TABLE sites (
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE CHECK (length(name) > 0),
  created_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))
);
CREATE TABLE encoders (
  id TEXT PRIMARY KEY CHECK (length(id) > 0),
  dim INTEGER NOT NULL CHECK (dim > 0),
  description TEXT NOT NULL DEFAULT ''
);
CREATE TABLE graphs (
  id INTEGER PRIMARY KEY,
  site_id INTEGER NOT NULL REFERENCES sites(id),
  encoder_id TEXT NOT NULL REFERENCES encoders(id),
  dim INTEGER NOT NULL CHECK (dim > 0),
  created_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  UNIQUE (site_id, encoder_id),
  UNIQUE (id, encoder_id, dim)
);
CREATE TABLE nodes (
  graph_id INTEGER NOT NULL,
  node_id INTEGER NOT NULL,
  stamp REAL NOT NULL,
  x REAL NOT NULL,
  y REAL NOT NULL,
  theta REAL NOT NULL,
  encoder_id TEXT NOT NULL,
  dim INTEGER NOT NULL CHECK (dim > 0),
  embedding BLOB NOT NULL CHECK (length(embedding) = 4 * dim),
  retired INTEGER NOT NULL DEFAULT 0 CHECK (retired IN (0, 1)),
  PRIMARY KEY (graph_id, node_id),
  FOREIGN KEY (graph_id, encoder_id, dim) REFERENCES graphs(id, encoder_id, dim)
);
CREATE TABLE edges (
  id INTEGER PRIMARY KEY,
  graph_id INTEGER NOT NULL,
  from_id INTEGER NOT NULL,
  to_id INTEGER NOT NULL,
  dx REAL NOT NULL,
  dy REAL NOT NULL,
  dtheta REAL NOT NULL,
  FOREIGN KEY (graph_id, from_id) REFERENCES nodes(graph_id, node_id) ON DELETE CASCADE,
  FOREIGN KEY (graph_id, to_id) REFERENCES nodes(graph_id, node_id) ON DELETE CASCADE
);
CREATE INDEX edges_from ON edges(graph_id, from_id);
CREATE INDEX edges_to ON edges(graph_id, to_id);
CREATE TABLE maps (
  site_id INTEGER NOT NULL REFERENCES sites(id),
  name TEXT NOT NULL CHECK (length(name) > 0),
  width INTEGER NOT NULL CHECK (width > 0),
  height INTEGER NOT NULL CHECK (height > 0),
  resolution REAL NOT NULL CHECK (resolution > 0),
  origin_x REAL NOT NULL,
  origin_y REAL NOT NULL,
  origin_yaw REAL NOT NULL,
  cells BLOB NOT NULL CHECK (length(cells) = width * height),
  updated_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  PRIMARY KEY (site_id, name)
);
)sql";

// Schema v2: missions and their events. 'seq' is one counter over every event of the file
// (AUTOINCREMENT never reuses a value, even after deletes), so a client that missed events
// resyncs with "everything after seq N". A mission's last fields fill in when it ends.
constexpr std::string_view kSchemaV2 = R"sql(
CREATE TABLE missions (
  id INTEGER PRIMARY KEY AUTOINCREMENT,
  site_id INTEGER NOT NULL REFERENCES sites(id),
  text TEXT NOT NULL,
  object TEXT NOT NULL CHECK (length(object) > 0),
  state TEXT NOT NULL CHECK (state IN ('accepted', 'executing', 'canceling', 'succeeded',
                                       'canceled', 'aborted')),
  reason TEXT NOT NULL DEFAULT '',
  created_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  updated_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  result TEXT NOT NULL DEFAULT '{}'
);
CREATE INDEX missions_state ON missions(state);
CREATE TABLE mission_events (
  seq INTEGER PRIMARY KEY AUTOINCREMENT,
  mission_id INTEGER NOT NULL REFERENCES missions(id),
  stamp REAL NOT NULL,
  type TEXT NOT NULL CHECK (length(type) > 0),
  payload TEXT NOT NULL DEFAULT '{}'
);
CREATE INDEX mission_events_mission ON mission_events(mission_id, seq);
)sql";

// Schema v3: a graph's revision, bumped in the transaction of every change of its nodes, so
// the "graph" stream's seq keeps increasing across restarts.
constexpr std::string_view kSchemaV3 = R"sql(
ALTER TABLE graphs ADD COLUMN revision INTEGER NOT NULL DEFAULT 0;
)sql";

// Schema v4: explorations, the robot's other activity. Their events join the missions' in
// mission_events (one seq over every activity, so one resync by seq covers both): the table is
// rebuilt with mission_id nullable and exploration_id beside it, exactly one of them set, seq
// values kept.
constexpr std::string_view kSchemaV4 = R"sql(
CREATE TABLE explorations (
  id INTEGER PRIMARY KEY AUTOINCREMENT,
  site_id INTEGER NOT NULL REFERENCES sites(id),
  state TEXT NOT NULL CHECK (state IN ('accepted', 'executing', 'canceling', 'succeeded',
                                       'canceled', 'aborted')),
  reason TEXT NOT NULL DEFAULT '',
  bounds TEXT NOT NULL DEFAULT '{}',
  progress TEXT NOT NULL DEFAULT '{}',
  result TEXT NOT NULL DEFAULT '{}',
  created_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  started_at TEXT,
  ended_at TEXT,
  updated_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))
);
CREATE INDEX explorations_state ON explorations(state);
CREATE TABLE activity_events (
  seq INTEGER PRIMARY KEY AUTOINCREMENT,
  mission_id INTEGER REFERENCES missions(id),
  exploration_id INTEGER REFERENCES explorations(id),
  stamp REAL NOT NULL,
  type TEXT NOT NULL CHECK (length(type) > 0),
  payload TEXT NOT NULL DEFAULT '{}',
  CHECK ((mission_id IS NULL) <> (exploration_id IS NULL))
);
INSERT INTO activity_events(seq, mission_id, stamp, type, payload)
  SELECT seq, mission_id, stamp, type, payload FROM mission_events ORDER BY seq;
DROP TABLE mission_events;
ALTER TABLE activity_events RENAME TO mission_events;
CREATE INDEX mission_events_mission ON mission_events(mission_id, seq);
CREATE INDEX mission_events_exploration ON mission_events(exploration_id, seq);
)sql";

// Schema v5: a node retired because a fresh view of its place no longer matched it keeps the
// node that replaced it and the stamp of that view (graph upkeep, StaleViewOptions).
constexpr std::string_view kSchemaV5 = R"sql(
ALTER TABLE nodes ADD COLUMN replaced_by INTEGER;
ALTER TABLE nodes ADD COLUMN retired_at REAL;
)sql";

constexpr std::array<Migration, 5> kMigrations = {{
    {1, "pose graph: sites, encoders, graphs, nodes, edges, maps", kSchemaV1},
    {2, "missions and mission events", kSchemaV2},
    {3, "graph revisions", kSchemaV3},
    {4, "explorations; their events beside the missions'", kSchemaV4},
    {5, "stale nodes: replaced_by and retired_at", kSchemaV5},
}};

constexpr std::string_view kCreateVersionTable = R"sql(
CREATE TABLE IF NOT EXISTS schema_version (
  version INTEGER PRIMARY KEY,
  description TEXT NOT NULL,
  applied_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))
);
)sql";

bool has_version_table(Database& db) {
  Statement query =
      db.prepare("SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = 'schema_version'");
  return query.step();
}

void throw_if_too_new(int found, const std::string& path) {
  if (found > latest_schema_version()) {
    throw DbError(DbErrorCode::kSchemaTooNew, path + " has schema_version " +
                                                  std::to_string(found) + ", newer than the " +
                                                  std::to_string(latest_schema_version()) +
                                                  " this build knows; refusing to open it");
  }
}

void apply(Database& db, const Migration& step) {
  Transaction transaction(db);
  db.exec(kCreateVersionTable);
  // Re-read under the write lock: another process may have migrated meanwhile.
  const int current = schema_version(db);
  throw_if_too_new(current, db.path().string());
  if (current >= step.version) return;
  db.exec(step.sql);
  Statement record = db.prepare("INSERT INTO schema_version(version, description) VALUES (?1, ?2)");
  record.bind(1, step.version).bind(2, step.description).run();
  transaction.commit();
}

}  // namespace

std::span<const Migration> migrations() { return kMigrations; }

int latest_schema_version() { return kMigrations.back().version; }

int schema_version(Database& db) {
  if (!has_version_table(db)) return 0;
  Statement query = db.prepare("SELECT COALESCE(MAX(version), 0) FROM schema_version");
  query.step();
  return static_cast<int>(query.column_int64(0));
}

void migrate(Database& db) {
  throw_if_too_new(schema_version(db), db.path().string());
  for (const Migration& step : kMigrations) {
    if (schema_version(db) < step.version) apply(db, step);
  }
}

}  // namespace vlpg
