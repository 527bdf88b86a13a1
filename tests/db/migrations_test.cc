#include "db/migrations.h"

#include <gtest/gtest.h>

#include "db/db_error.h"
#include "db/graph_store.h"
#include "tests/db/db_test_util.h"

namespace vlpg {
namespace {

using testing::TempDir;

using testing::quiet_writer;

int table_count(Database& db) {
  Statement query = db.prepare("SELECT COUNT(*) FROM sqlite_master WHERE type = 'table'");
  query.step();
  return static_cast<int>(query.column_int64(0));
}

TEST(MigrationsTest, VersionsAreOrderedWithoutGaps) {
  int expected = 1;
  for (const Migration& step : migrations()) EXPECT_EQ(step.version, expected++);
  EXPECT_EQ(latest_schema_version(), 5);
}

TEST(MigrationsTest, FreshOpenMigratesToTheLatestVersion) {
  TempDir dir;
  const auto path = dir.file("nested/folder/vlpg.db");
  { GraphStore::open(path, testing::quiet()); }
  Database db(path, quiet_writer());
  EXPECT_EQ(schema_version(db), 5);
  for (const char* table :
       {"sites", "encoders", "graphs", "nodes", "edges", "maps", "missions", "mission_events"}) {
    Statement query = db.prepare("SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = ?1");
    EXPECT_TRUE(query.bind(1, table).step()) << table;
  }
}

TEST(MigrationsTest, AVersionOneFileGainsTheMissionTablesAndKeepsItsGraph) {
  TempDir dir;
  const auto path = dir.file("vlpg.db");
  {
    GraphStore store = GraphStore::open(path, testing::quiet());
    store.register_encoder("enc", 4, "test");
    store.ensure_site("home");
  }
  {  // Turn the file back into what a version-1 build wrote.
    Database db(path, quiet_writer());
    db.exec(
        "DROP TABLE mission_events; DROP TABLE explorations; DROP TABLE missions; "
        "ALTER TABLE graphs DROP COLUMN revision; "
        "ALTER TABLE nodes DROP COLUMN replaced_by; ALTER TABLE nodes DROP COLUMN retired_at; "
        "DELETE FROM schema_version WHERE version >= 2;");
    EXPECT_EQ(schema_version(db), 1);
  }
  { GraphStore::open(path, testing::quiet()); }
  Database db(path, quiet_writer());
  EXPECT_EQ(schema_version(db), 5);
  Statement missions = db.prepare("SELECT 1 FROM sqlite_master WHERE name = 'missions'");
  EXPECT_TRUE(missions.step());
  Statement sites = db.prepare("SELECT COUNT(*) FROM sites WHERE name = 'home'");
  ASSERT_TRUE(sites.step());
  EXPECT_EQ(sites.column_int64(0), 1);
}

TEST(MigrationsTest, ReopenIsIdempotent) {
  TempDir dir;
  const auto path = dir.file("vlpg.db");
  {
    GraphStore store = GraphStore::open(path, testing::quiet());
    store.register_encoder("enc", 4, "test");
    store.ensure_site("home");
  }
  int tables_after_first = 0;
  {
    Database db(path, quiet_writer());
    tables_after_first = table_count(db);
  }
  { GraphStore::open(path, testing::quiet()); }
  {
    Database db(path, quiet_writer());
    migrate(db);  // Directly, too: nothing pending, nothing done.
    EXPECT_EQ(schema_version(db), 5);
    EXPECT_EQ(table_count(db), tables_after_first);
    Statement rows = db.prepare("SELECT COUNT(*) FROM schema_version");
    rows.step();
    EXPECT_EQ(rows.column_int64(0), 5);
  }
  GraphStore store = GraphStore::open(path, testing::quiet());
  EXPECT_EQ(store.ensure_site("home").value, 1) << "data survived the reopen";
}

TEST(MigrationsTest, RefusesNewerSchema) {
  TempDir dir;
  const auto path = dir.file("future.db");
  {
    Database db(path, quiet_writer());
    db.exec(
        "CREATE TABLE schema_version (version INTEGER PRIMARY KEY, description TEXT NOT NULL,"
        " applied_at TEXT NOT NULL DEFAULT '');"
        "INSERT INTO schema_version(version, description) VALUES (999, 'from the future');");
  }
  try {
    GraphStore::open(path, testing::quiet());
    FAIL() << "opened a schema_version 999 file";
  } catch (const DbError& error) {
    EXPECT_EQ(error.code(), DbErrorCode::kSchemaTooNew);
    EXPECT_NE(std::string(error.what()).find("999"), std::string::npos) << error.what();
  }
  Database db(path, quiet_writer());
  EXPECT_EQ(table_count(db), 1) << "nothing was created in the refused file";
}

}  // namespace
}  // namespace vlpg
