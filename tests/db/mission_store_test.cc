#include "db/mission_store.h"

#include <gtest/gtest.h>

#include <map>
#include <string>

#include "db/db_error.h"
#include "tests/db/db_test_util.h"

namespace vlpg {
namespace {

using testing::TempDir;

class MissionStoreTest : public ::testing::Test {
 protected:
  TempDir dir_;
  GraphStore store_ = GraphStore::open(dir_.file("vlpg.db"), testing::quiet());
  SiteId site_ = store_.ensure_site("home");
  MissionStore missions_{store_};
};

TEST_F(MissionStoreTest, CreateWritesTheMissionAndItsFirstEvent) {
  const std::int64_t id = missions_.create(site_, "view the stove", "stove", "accepted", 1.5, "{}");
  const std::optional<MissionRow> row = missions_.get(id);
  ASSERT_TRUE(row.has_value());
  EXPECT_EQ(row->text, "view the stove");
  EXPECT_EQ(row->object, "stove");
  EXPECT_EQ(row->state, "accepted");
  EXPECT_EQ(row->result, "{}");
  const std::vector<MissionEventRow> events = missions_.events_after(0, id, 10);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].type, "accepted");
  EXPECT_DOUBLE_EQ(events[0].stamp_s, 1.5);
}

TEST_F(MissionStoreTest, EventsCarryOneIncreasingSeqAcrossMissions) {
  const std::int64_t a = missions_.create(site_, "view the stove", "stove", "accepted", 0, "{}");
  const std::int64_t b = missions_.create(site_, "view the tv", "tv", "accepted", 0, "{}");
  const std::int64_t s1 =
      missions_.append_event(a, 1, "phase", "{\"phase\":\"navigate\"}", "executing");
  const std::int64_t s2 = missions_.append_event(b, 2, "phase", "{}");
  const std::int64_t s3 = missions_.append_event(a, 3, "succeeded", "{}", "succeeded", "",
                                                 "{\"angular_error_deg\":2.5}");
  EXPECT_LT(s1, s2);
  EXPECT_LT(s2, s3);
  EXPECT_EQ(missions_.last_seq(), s3);
  EXPECT_EQ(missions_.events_after(s1, std::nullopt, 10).size(), 2u);
  EXPECT_EQ(missions_.events_after(0, a, 10).size(), 3u);
  EXPECT_EQ(missions_.get(a)->state, "succeeded");
  EXPECT_EQ(missions_.get(a)->result, "{\"angular_error_deg\":2.5}");
  EXPECT_EQ(missions_.get(b)->state, "accepted") << "an event without a state moves nothing";
}

TEST_F(MissionStoreTest, ListFiltersByStateNewestFirstAndPages) {
  for (int i = 0; i < 5; ++i) missions_.create(site_, "t", "stove", "accepted", 0, "{}");
  missions_.append_event(2, 1, "aborted", "{}", "aborted", "robot disconnected");
  const std::vector<MissionRow> all = missions_.list(std::nullopt, 10);
  ASSERT_EQ(all.size(), 5u);
  EXPECT_EQ(all.front().id, 5);
  EXPECT_EQ(missions_.list("aborted", 10).size(), 1u);
  EXPECT_EQ(missions_.list("aborted", 10)[0].reason, "robot disconnected");
  EXPECT_EQ(missions_.count_by_state(),
            (std::map<std::string, int>{{"aborted", 1}, {"accepted", 4}}));
  const std::vector<MissionRow> page = missions_.list(std::nullopt, 2, 4);
  ASSERT_EQ(page.size(), 2u);
  EXPECT_EQ(page[0].id, 3);
  EXPECT_EQ(page[1].id, 2);
}

TEST_F(MissionStoreTest, RejectsUnknownMissionsAndStatesAndChangesNothing) {
  const std::int64_t id = missions_.create(site_, "t", "stove", "accepted", 0, "{}");
  const std::int64_t seq = missions_.last_seq();
  try {
    missions_.append_event(99, 0, "phase", "{}");
    FAIL() << "appended to an unknown mission";
  } catch (const DbError& e) {
    EXPECT_EQ(e.code(), DbErrorCode::kUnknownMission);
  }
  EXPECT_THROW(missions_.append_event(id, 0, "x", "{}", "flying"), DbError);
  EXPECT_EQ(missions_.last_seq(), seq) << "the refused state change wrote no event";
  EXPECT_EQ(missions_.get(id)->state, "accepted");
  EXPECT_THROW(missions_.create(SiteId{42}, "t", "stove", "accepted", 0, "{}"), DbError);
  EXPECT_FALSE(missions_.get(99).has_value());
}

TEST_F(MissionStoreTest, AbortUnfinishedEndsOnlyOpenMissionsAndSurvivesReopen) {
  const std::int64_t open = missions_.create(site_, "t", "stove", "executing", 0, "{}");
  const std::int64_t ended = missions_.create(site_, "t", "tv", "accepted", 0, "{}");
  missions_.append_event(ended, 1, "succeeded", "{}", "succeeded");
  EXPECT_EQ(missions_.abort_unfinished("service restarted", 2, "{}"), 1);
  EXPECT_EQ(missions_.abort_unfinished("service restarted", 2, "{}"), 0);
  GraphStore reopened = GraphStore::open(dir_.file("vlpg.db"), testing::quiet());
  MissionStore again(reopened);
  EXPECT_EQ(again.get(open)->state, "aborted");
  EXPECT_EQ(again.get(open)->reason, "service restarted");
  EXPECT_EQ(again.get(ended)->state, "succeeded");
  EXPECT_EQ(again.events_after(0, open, 10).back().type, "aborted");
}

}  // namespace
}  // namespace vlpg
