#ifndef VLPG_DB_MISSION_STORE_H_
#define VLPG_DB_MISSION_STORE_H_

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "db/graph_store.h"
#include "db/store_types.h"

namespace vlpg {

// A mission as stored (schema v2). 'result' is the service's JSON text of the outcome.
struct MissionRow {
  std::int64_t id = 0;
  SiteId site;
  std::string text;    // What the person typed.
  std::string object;  // The object phrase extracted from it.
  std::string state;   // accepted | executing | canceling | succeeded | canceled | aborted.
  std::string reason;  // Why it ended other than in success.
  std::string created_at;
  std::string updated_at;
  std::string result;  // JSON text, "{}" until the mission ends.
};

// One stored mission event; 'seq' increases over every event of the file.
struct MissionEventRow {
  std::int64_t seq = 0;
  std::int64_t mission_id = 0;
  double stamp_s = 0.0;
  std::string type;
  std::string payload;  // JSON text.
};

// Missions and their events in the store's file, written through the GraphStore's single
// write connection, every call one transaction: an acknowledged event survives a kill -9.
class MissionStore {
 public:
  // Keeps a reference to 'store', which must outlive this object.
  explicit MissionStore(GraphStore& store) : store_(store) {}

  // A new mission in 'state' with its first event; returns its id. kUnknownSite, kConstraint.
  std::int64_t create(SiteId site, std::string_view text, std::string_view object,
                      std::string_view state, double stamp_s, std::string_view event_payload);
  // Appends an event and, when 'state' is set, moves the mission there (with 'reason' and,
  // when not empty, 'result') in the same transaction. Returns the event's seq.
  // kUnknownMission, kConstraint for an unknown state.
  std::int64_t append_event(std::int64_t mission, double stamp_s, std::string_view type,
                            std::string_view payload,
                            std::optional<std::string_view> state = std::nullopt,
                            std::string_view reason = "", std::string_view result = "");
  std::optional<MissionRow> get(std::int64_t mission);
  // Newest first; only 'state' when set; at most 'limit' rows with id < 'before_id' (0: any).
  std::vector<MissionRow> list(std::optional<std::string_view> state, int limit,
                               std::int64_t before_id = 0);
  // Events with seq > 'after_seq', oldest first, of 'mission' when set, at most 'limit'.
  std::vector<MissionEventRow> events_after(std::int64_t after_seq,
                                            std::optional<std::int64_t> mission, int limit);
  // Missions per state (states without missions are absent), one indexed query.
  std::map<std::string, int> count_by_state();
  // The highest seq written so far (0 when none).
  std::int64_t last_seq();
  // Every mission not yet ended becomes aborted with 'reason' and an "aborted" event carrying
  // 'payload' (a restart after a crash, or a shutdown with missions in flight). Returns how many.
  int abort_unfinished(std::string_view reason, double stamp_s, std::string_view payload);

 private:
  GraphStore& store_;
};

}  // namespace vlpg

#endif  // VLPG_DB_MISSION_STORE_H_
