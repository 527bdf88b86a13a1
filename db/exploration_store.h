#ifndef VLPG_DB_EXPLORATION_STORE_H_
#define VLPG_DB_EXPLORATION_STORE_H_

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/nav/mission_types.h"
#include "db/database.h"
#include "db/store_types.h"

namespace vlpg {

// An exploration as stored (schema v4): it moves through the missions' states. 'bounds',
// 'progress' and 'result' are the service's JSON text; the stamps are empty until they happen.
struct ExplorationRow {
  std::int64_t id = 0;
  SiteId site;
  MissionState state = MissionState::kAccepted;
  std::string reason;    // Why it ended other than in success.
  std::string bounds;    // JSON text, as requested.
  std::string progress;  // JSON text, the latest progress ("{}" before any).
  std::string result;    // JSON text, "{}" until it ends.
  std::string created_at;
  std::string started_at;  // When it left the queue.
  std::string ended_at;    // When it reached a terminal state.
};

// Explorations and their events in a StoreFile, over its single write connection; every call is
// one transaction. The events share mission_events (and its seq) with the missions', with
// exploration_id set; their 'type' is the service's name for the step.
class ExplorationStore {
 public:
  // Over 'writer', the migrated write connection of a StoreFile, which must outlive this.
  explicit ExplorationStore(Database& writer) : db_(writer) {}

  // A new exploration of 'site', accepted, with its "accepted" event; returns its id.
  // kUnknownSite.
  std::int64_t create(SiteId site, std::string_view bounds, double stamp_s,
                      std::string_view event_payload);
  // Appends an event of 'type' and, when 'state' is set, moves the exploration there (with
  // 'reason' and, when not empty, 'result'; started_at set on kExecuting, ended_at on a terminal
  // state), in one transaction. Returns the event's seq. kUnknownExploration.
  std::int64_t append_event(std::int64_t exploration, double stamp_s, std::string_view type,
                            std::string_view payload,
                            std::optional<MissionState> state = std::nullopt,
                            std::string_view reason = "", std::string_view result = "");
  // Replaces the progress JSON text (no event: progress comes at up to 2 Hz).
  void set_progress(std::int64_t exploration, std::string_view progress);
  std::optional<ExplorationRow> get(std::int64_t exploration);
  // Newest first; only 'state' when set; at most 'limit' rows with id < 'before_id' (0: any).
  std::vector<ExplorationRow> list(std::optional<MissionState> state, int limit,
                                   std::int64_t before_id = 0);
  // The highest seq of any activity's event (0 when none).
  std::int64_t last_seq();
  std::map<MissionState, int> count_by_state();
  // Every exploration not yet ended becomes aborted with 'reason' and an "aborted" event with
  // 'payload'. Returns how many.
  int abort_unfinished(std::string_view reason, double stamp_s, std::string_view payload);

 private:
  Database& db_;
};

}  // namespace vlpg

#endif  // VLPG_DB_EXPLORATION_STORE_H_
