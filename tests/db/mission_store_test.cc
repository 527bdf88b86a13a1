#include "db/mission_store.h"

#include <gtest/gtest.h>

#include <map>
#include <string>

#include "db/db_error.h"
#include "db/statement.h"
#include "db/store_file.h"
#include "tests/db/db_test_util.h"

namespace vlpg {
namespace {

using testing::TempDir;

class MissionStoreTest : public ::testing::Test {
 protected:
  TempDir dir_;
  StoreFile file_{dir_.file("vlpg.db"), testing::quiet()};
  SiteId site_ = file_.graphs().ensure_site("home");
  MissionStore& missions_ = file_.missions();
};

TEST_F(MissionStoreTest, CreateWritesTheMissionAndItsFirstEvent) {
  const std::int64_t id = missions_.create(site_, "view the stove", "stove", 1.5, "{}");
  const std::optional<MissionRow> row = missions_.get(id);
  ASSERT_TRUE(row.has_value());
  EXPECT_EQ(row->text, "view the stove");
  EXPECT_EQ(row->object, "stove");
  EXPECT_EQ(row->state, MissionState::kAccepted);
  EXPECT_EQ(row->result, "{}");
  const std::vector<MissionEventRow> events = missions_.events_after(0, id, 10);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].type, "accepted");
  EXPECT_DOUBLE_EQ(events[0].stamp_s, 1.5);
}

TEST_F(MissionStoreTest, EventsCarryOneIncreasingSeqAcrossMissions) {
  const std::int64_t a = missions_.create(site_, "view the stove", "stove", 0, "{}");
  const std::int64_t b = missions_.create(site_, "view the tv", "tv", 0, "{}");
  const std::int64_t s1 = missions_.append_event(
      a, 1, MissionEventKind::kPhase, "{\"phase\":\"navigate\"}", MissionState::kExecuting);
  const std::int64_t s2 = missions_.append_event(b, 2, MissionEventKind::kPhase, "{}");
  const std::int64_t s3 =
      missions_.append_event(a, 3, MissionEventKind::kSucceeded, "{}", MissionState::kSucceeded, "",
                             "{\"angular_error_deg\":2.5}");
  EXPECT_LT(s1, s2);
  EXPECT_LT(s2, s3);
  EXPECT_EQ(missions_.last_seq(), s3);
  EXPECT_EQ(missions_.events_after(s1, std::nullopt, 10).size(), 2u);
  EXPECT_EQ(missions_.events_after(0, a, 10).size(), 3u);
  EXPECT_EQ(missions_.get(a)->state, MissionState::kSucceeded);
  EXPECT_EQ(missions_.get(a)->result, "{\"angular_error_deg\":2.5}");
  EXPECT_EQ(missions_.get(b)->state, MissionState::kAccepted)
      << "an event without a state moves nothing";
}

TEST_F(MissionStoreTest, ListFiltersByStateNewestFirstAndPages) {
  for (int i = 0; i < 5; ++i) missions_.create(site_, "t", "stove", 0, "{}");
  missions_.append_event(2, 1, MissionEventKind::kAborted, "{}", MissionState::kAborted,
                         "robot disconnected");
  const std::vector<MissionRow> all = missions_.list(std::nullopt, 10);
  ASSERT_EQ(all.size(), 5u);
  EXPECT_EQ(all.front().id, 5);
  EXPECT_EQ(missions_.list(MissionState::kAborted, 10).size(), 1u);
  EXPECT_EQ(missions_.list(MissionState::kAborted, 10)[0].reason, "robot disconnected");
  EXPECT_EQ(
      missions_.count_by_state(),
      (std::map<MissionState, int>{{MissionState::kAborted, 1}, {MissionState::kAccepted, 4}}));
  const std::vector<MissionRow> page = missions_.list(std::nullopt, 2, 4);
  ASSERT_EQ(page.size(), 2u);
  EXPECT_EQ(page[0].id, 3);
  EXPECT_EQ(page[1].id, 2);
}

TEST_F(MissionStoreTest, RejectsUnknownMissionsAndSitesAndChangesNothing) {
  const std::int64_t id = missions_.create(site_, "t", "stove", 0, "{}");
  const std::int64_t seq = missions_.last_seq();
  try {
    missions_.append_event(99, 0, MissionEventKind::kPhase, "{}");
    FAIL() << "appended to an unknown mission";
  } catch (const DbError& e) {
    EXPECT_EQ(e.code(), DbErrorCode::kUnknownMission);
  }
  EXPECT_EQ(missions_.last_seq(), seq) << "the refused event was not written";
  EXPECT_EQ(missions_.get(id)->state, MissionState::kAccepted);
  EXPECT_THROW(missions_.create(SiteId{42}, "t", "stove", 0, "{}"), DbError);
  EXPECT_FALSE(missions_.get(99).has_value());
}

TEST_F(MissionStoreTest, StatesAndKindsAreStoredByTheirNames) {
  const std::int64_t id = missions_.create(site_, "t", "stove", 0, "{}");
  missions_.append_event(id, 1, MissionEventKind::kNextCluster, "{}", MissionState::kCanceling);
  DatabaseOptions read_only;
  read_only.read_only = true;
  read_only.log_open = false;
  Database reader(dir_.file("vlpg.db"), read_only);
  Statement q = reader.prepare("SELECT state FROM missions WHERE id = ?1");
  ASSERT_TRUE(q.bind(1, id).step());
  EXPECT_EQ(q.column_text(0), "canceling");
  EXPECT_EQ(missions_.events_after(0, id, 10).back().type, "next_cluster");
}

TEST_F(MissionStoreTest, LatestProbabilityMapIsTheNewestEventsMap) {
  const std::int64_t id = missions_.create(site_, "t", "stove", 0, "{}");
  const std::int64_t other = missions_.create(site_, "t", "tv", 0, "{}");
  EXPECT_FALSE(missions_.latest_probability_map(id).has_value());
  missions_.append_event(id, 1, MissionEventKind::kReplan,
                         R"({"message":"a","probability_map":{"width":1,"p_l":"AA=="}})");
  missions_.append_event(id, 2, MissionEventKind::kReplan,
                         R"({"message":"b","probability_map":{"width":2,"p_l":"AAA="}})");
  missions_.append_event(id, 3, MissionEventKind::kPhase, R"({"message":"no map"})");
  missions_.append_event(other, 4, MissionEventKind::kReplan, R"({"probability_map":{"width":3}})");
  EXPECT_EQ(missions_.latest_probability_map(id), R"({"width":2,"p_l":"AAA="})");
  EXPECT_EQ(missions_.latest_probability_map(other), R"({"width":3})");
  missions_.append_event(id, 5, MissionEventKind::kAborted, R"({"probability_map":{"width":4}})",
                         MissionState::kAborted, "not found");
  EXPECT_EQ(missions_.latest_probability_map(id), R"({"width":4})");
}

TEST_F(MissionStoreTest, FinalFrameIsTheEndEventsFrame) {
  const std::int64_t id = missions_.create(site_, "t", "stove", 0, "{}");
  missions_.append_event(id, 1, MissionEventKind::kDetected, R"({"frame":{"jpeg":"early"}})");
  EXPECT_FALSE(missions_.final_frame_jpeg(id).has_value()) << "only the end event's frame counts";
  missions_.append_event(id, 2, MissionEventKind::kSucceeded, R"({"frame":{"jpeg":"/9j/"}})",
                         MissionState::kSucceeded);
  EXPECT_EQ(missions_.final_frame_jpeg(id), "/9j/");
  const std::int64_t none = missions_.create(site_, "t", "tv", 0, "{}");
  missions_.append_event(none, 3, MissionEventKind::kAborted, "{}", MissionState::kAborted, "x");
  EXPECT_FALSE(missions_.final_frame_jpeg(none).has_value());
}

TEST_F(MissionStoreTest, AbortUnfinishedEndsOnlyOpenMissionsAndSurvivesReopen) {
  const std::int64_t open = missions_.create(site_, "t", "stove", 0, "{}");
  const std::int64_t ended = missions_.create(site_, "t", "tv", 0, "{}");
  missions_.append_event(ended, 1, MissionEventKind::kSucceeded, "{}", MissionState::kSucceeded);
  missions_.append_event(open, 1, MissionEventKind::kPhase, "{}", MissionState::kExecuting);
  EXPECT_EQ(missions_.abort_unfinished("service restarted", 2, "{}"), 1);
  EXPECT_EQ(missions_.abort_unfinished("service restarted", 2, "{}"), 0);
  StoreFile reopened(dir_.file("vlpg.db"), testing::quiet());
  MissionStore& again = reopened.missions();
  EXPECT_EQ(again.get(open)->state, MissionState::kAborted);
  EXPECT_EQ(again.get(open)->reason, "service restarted");
  EXPECT_EQ(again.get(ended)->state, MissionState::kSucceeded);
  EXPECT_EQ(again.events_after(0, open, 10).back().type, "aborted");
}

}  // namespace
}  // namespace vlpg
