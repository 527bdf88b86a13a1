#include "db/exploration_store.h"

#include <gtest/gtest.h>

#include <string>

#include "db/db_error.h"
#include "db/migrations.h"
#include "db/statement.h"
#include "db/store_file.h"
#include "tests/db/db_test_util.h"

namespace vlpg {
namespace {

using testing::TempDir;

using testing::quiet_writer;

class ExplorationStoreTest : public ::testing::Test {
 protected:
  TempDir dir_;
  StoreFile file_{dir_.file("vlpg.db"), testing::quiet()};
  SiteId site_ = file_.graphs().ensure_site("home");
  ExplorationStore& explorations_ = file_.explorations();
  MissionStore& missions_ = file_.missions();
};

TEST_F(ExplorationStoreTest, MovesThroughTheStatesWithItsStamps) {
  const std::int64_t id = explorations_.create(site_, R"({"max_robot_time_s":120})", 0.0, "{}");
  std::optional<ExplorationRow> row = explorations_.get(id);
  ASSERT_TRUE(row.has_value());
  EXPECT_EQ(row->state, MissionState::kAccepted);
  EXPECT_EQ(row->bounds, R"({"max_robot_time_s":120})");
  EXPECT_TRUE(row->started_at.empty());
  explorations_.append_event(id, 1.0, "started", "{}", MissionState::kExecuting);
  explorations_.set_progress(id, R"({"nodes_added":3})");
  row = explorations_.get(id);
  EXPECT_EQ(row->state, MissionState::kExecuting);
  EXPECT_FALSE(row->started_at.empty());
  EXPECT_TRUE(row->ended_at.empty());
  EXPECT_EQ(row->progress, R"({"nodes_added":3})");
  explorations_.append_event(id, 9.0, "succeeded", "{}", MissionState::kSucceeded, "",
                             R"({"stop":"no_reachable_frontier"})");
  row = explorations_.get(id);
  EXPECT_EQ(row->state, MissionState::kSucceeded);
  EXPECT_FALSE(row->ended_at.empty());
  EXPECT_EQ(row->result, R"({"stop":"no_reachable_frontier"})");
  EXPECT_EQ(explorations_.count_by_state()[MissionState::kSucceeded], 1);
  EXPECT_THROW(explorations_.append_event(id + 1, 0.0, "started", "{}"), DbError);
}

TEST_F(ExplorationStoreTest, EventsShareOneSeqWithTheMissions) {
  const std::int64_t mission = missions_.create(site_, "view the stove", "stove", 0.0, "{}");
  const std::int64_t exploration = explorations_.create(site_, "{}", 0.0, "{}");
  missions_.append_event(mission, 1.0, MissionEventKind::kPhase, "{}");
  const std::vector<MissionEventRow> all = missions_.events_after(0, std::nullopt, 10);
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[0].mission_id, mission);
  EXPECT_FALSE(all[0].exploration_id);
  EXPECT_EQ(all[1].mission_id, 0);
  EXPECT_EQ(all[1].exploration_id, exploration);
  EXPECT_EQ(all[1].type, "accepted");
  EXPECT_LT(all[0].seq, all[1].seq);
  EXPECT_LT(all[1].seq, all[2].seq);
  EXPECT_EQ(missions_.events_after(0, mission, 10).size(), 2u) << "a mission's own events";
  EXPECT_EQ(explorations_.last_seq(), all[2].seq);
}

TEST_F(ExplorationStoreTest, AbortUnfinishedEndsOnlyTheOpenOnes) {
  const std::int64_t done = explorations_.create(site_, "{}", 0.0, "{}");
  explorations_.append_event(done, 1.0, "canceled", "{}", MissionState::kCanceled, "asked");
  const std::int64_t open = explorations_.create(site_, "{}", 0.0, "{}");
  explorations_.append_event(open, 1.0, "started", "{}", MissionState::kExecuting);
  EXPECT_EQ(explorations_.abort_unfinished("service restarted", 0.0, "{}"), 1);
  EXPECT_EQ(explorations_.get(open)->state, MissionState::kAborted);
  EXPECT_EQ(explorations_.get(open)->reason, "service restarted");
  EXPECT_EQ(explorations_.get(done)->state, MissionState::kCanceled);
  EXPECT_EQ(explorations_.list(std::nullopt, 10).front().id, open) << "newest first";
}

TEST(ExplorationMigrationTest, AVersionThreeFileKeepsItsMissionEventsAndTheirSeq) {
  TempDir dir;
  const auto path = dir.file("vlpg.db");
  std::int64_t mission = 0;
  {
    StoreFile file(path, testing::quiet());
    const SiteId site = file.graphs().ensure_site("home");
    mission = file.missions().create(site, "view the stove", "stove", 0.0, R"({"a":1})");
    file.missions().append_event(mission, 1.0, MissionEventKind::kPhase, R"({"b":2})");
  }
  {  // Turn the file back into what a version-3 build wrote.
    Database db(path, quiet_writer());
    db.exec(
        "CREATE TABLE v3_events (seq INTEGER PRIMARY KEY AUTOINCREMENT, mission_id INTEGER NOT "
        "NULL REFERENCES missions(id), stamp REAL NOT NULL, type TEXT NOT NULL, payload TEXT NOT "
        "NULL DEFAULT '{}'); INSERT INTO v3_events SELECT seq, mission_id, stamp, type, payload "
        "FROM mission_events; DROP TABLE mission_events; DROP TABLE explorations; ALTER TABLE "
        "v3_events RENAME TO mission_events; ALTER TABLE nodes DROP COLUMN replaced_by; ALTER "
        "TABLE "
        "nodes DROP COLUMN retired_at; DELETE FROM schema_version WHERE version >= 4;");
    EXPECT_EQ(schema_version(db), 3);
  }
  StoreFile file(path, testing::quiet());
  const std::vector<MissionEventRow> events = file.missions().events_after(0, mission, 10);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].seq, 1);
  EXPECT_EQ(events[1].seq, 2);
  EXPECT_EQ(events[1].payload, R"({"b":2})");
  const std::int64_t next =
      file.missions().append_event(mission, 2.0, MissionEventKind::kPhase, "{}");
  EXPECT_EQ(next, 3) << "seq continues after the rebuilt table's";
}

}  // namespace
}  // namespace vlpg
