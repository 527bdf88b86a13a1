#ifndef VLPG_DB_MISSION_STORE_H_
#define VLPG_DB_MISSION_STORE_H_

#include <cstdint>
#include <initializer_list>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/nav/mission_types.h"
#include "db/database.h"
#include "db/store_types.h"

namespace vlpg {

// A mission as stored (schema v2). 'result' is the service's JSON text of the outcome.
struct MissionRow {
  std::int64_t id = 0;
  SiteId site;
  std::string text;    // What the person typed.
  std::string object;  // The object phrase extracted from it.
  MissionState state = MissionState::kAccepted;
  std::string reason;  // Why it ended other than in success.
  std::string created_at;
  std::string updated_at;
  std::string result;  // JSON text, "{}" until the mission ends.
};

// One stored mission event; 'seq' increases over every event of the file.
struct MissionEventRow {
  std::int64_t seq = 0;
  std::int64_t mission_id = 0;                 // 0 for an exploration's event.
  std::optional<std::int64_t> exploration_id;  // Set for an exploration's event (schema v4).
  double stamp_s = 0.0;
  std::string type;     // A MissionEventKind's name, as stored (files outlive builds).
  std::string payload;  // JSON text.
};

// Missions and their events in a StoreFile, written through its single write connection,
// every call one transaction: an acknowledged event survives a kill -9.
// States and event kinds are typed here and stored by name (the schema's CHECK lists the same
// states).
class MissionStore {
 public:
  // Over 'writer', the migrated write connection of a StoreFile, which must outlive this.
  explicit MissionStore(Database& writer) : db_(writer) {}

  // A new mission, accepted, with its kAccepted event; returns its id. kUnknownSite,
  // kConstraint.
  std::int64_t create(SiteId site, std::string_view text, std::string_view object, double stamp_s,
                      std::string_view event_payload);
  // Appends an event and, when 'state' is set, moves the mission there (with 'reason' and,
  // when not empty, 'result') in the same transaction. Returns the event's seq.
  // kUnknownMission.
  std::int64_t append_event(std::int64_t mission, double stamp_s, MissionEventKind kind,
                            std::string_view payload,
                            std::optional<MissionState> state = std::nullopt,
                            std::string_view reason = "", std::string_view result = "");
  std::optional<MissionRow> get(std::int64_t mission);
  // Newest first; only 'state' when set; at most 'limit' rows with id < 'before_id' (0: any).
  std::vector<MissionRow> list(std::optional<MissionState> state, int limit,
                               std::int64_t before_id = 0);
  // Events with seq > 'after_seq', oldest first, of 'mission' when set (else of every mission
  // and exploration), at most 'limit'.
  std::vector<MissionEventRow> events_after(std::int64_t after_seq,
                                            std::optional<std::int64_t> mission, int limit);
  // The JSON text of the 'probability_map' member of the newest event of 'mission' that has
  // one, extracted by SQLite (the events are not read back); nullopt when none has.
  std::optional<std::string> latest_probability_map(std::int64_t mission);
  // The base64 text of the 'frame.jpeg' member of the end event of 'mission' (the camera frame
  // it ended on); nullopt while it runs or when the robot sent no frame.
  std::optional<std::string> final_frame_jpeg(std::int64_t mission);
  // Missions per state (states without missions are absent), one indexed query.
  std::map<MissionState, int> count_by_state();
  // The highest seq written so far (0 when none).
  std::int64_t last_seq();
  // Every mission not yet ended becomes aborted with 'reason' and an "aborted" event carrying
  // 'payload' (a restart after a crash, or a shutdown with missions in flight). Returns how many.
  int abort_unfinished(std::string_view reason, double stamp_s, std::string_view payload);

 private:
  // The JSON text at 'json_path' of the newest event of 'mission' of one of 'kinds' that has it.
  std::optional<std::string> newest_member(std::int64_t mission, std::string_view json_path,
                                           std::initializer_list<MissionEventKind> kinds);

  Database& db_;
};

}  // namespace vlpg

#endif  // VLPG_DB_MISSION_STORE_H_
