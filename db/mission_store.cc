#include "db/mission_store.h"

#include "db/db_error.h"
#include "db/statement.h"
#include "db/transaction.h"

namespace vlpg {
namespace {

constexpr std::string_view kNow = "strftime('%Y-%m-%dT%H:%M:%fZ', 'now')";
constexpr std::string_view kMissionColumns =
    "id, site_id, text, object, state, reason, created_at, updated_at, result";

MissionState state_of(const std::string& name) {
  const std::optional<MissionState> state = mission_state_named(name);
  if (!state) throw DbError(DbErrorCode::kCorruptRow, "unknown mission state '" + name + "'");
  return *state;
}

MissionRow read_mission(const Statement& q) {
  MissionRow row;
  row.id = q.column_int64(0);
  row.site = SiteId{q.column_int64(1)};
  row.text = q.column_text(2);
  row.object = q.column_text(3);
  row.state = state_of(q.column_text(4));
  row.reason = q.column_text(5);
  row.created_at = q.column_text(6);
  row.updated_at = q.column_text(7);
  row.result = q.column_text(8);
  return row;
}

std::int64_t insert_event(Database& db, std::int64_t mission, double stamp_s, MissionEventKind kind,
                          std::string_view payload) {
  db.prepare("INSERT INTO mission_events(mission_id, stamp, type, payload) VALUES (?1, ?2, ?3, ?4)")
      .bind(1, mission)
      .bind(2, stamp_s)
      .bind(3, to_string(kind))
      .bind(4, payload)
      .run();
  return db.last_insert_rowid();
}

}  // namespace

std::int64_t MissionStore::create(SiteId site, std::string_view text, std::string_view object,
                                  double stamp_s, std::string_view event_payload) {
  Database& db = db_;
  Transaction transaction(db);
  Statement exists = db.prepare("SELECT 1 FROM sites WHERE id = ?1");
  if (!exists.bind(1, site.value).step()) {
    throw DbError(DbErrorCode::kUnknownSite, "no site " + std::to_string(site.value));
  }
  db.prepare("INSERT INTO missions(site_id, text, object, state) VALUES (?1, ?2, ?3, ?4)")
      .bind(1, site.value)
      .bind(2, text)
      .bind(3, object)
      .bind(4, to_string(MissionState::kAccepted))
      .run();
  const std::int64_t id = db.last_insert_rowid();
  insert_event(db, id, stamp_s, MissionEventKind::kAccepted, event_payload);
  transaction.commit();
  return id;
}

std::int64_t MissionStore::append_event(std::int64_t mission, double stamp_s, MissionEventKind kind,
                                        std::string_view payload, std::optional<MissionState> state,
                                        std::string_view reason, std::string_view result) {
  Database& db = db_;
  Transaction transaction(db);
  Statement exists = db.prepare("SELECT 1 FROM missions WHERE id = ?1");
  if (!exists.bind(1, mission).step()) {
    throw DbError(DbErrorCode::kUnknownMission, "no mission " + std::to_string(mission));
  }
  const std::int64_t seq = insert_event(db, mission, stamp_s, kind, payload);
  if (state) {
    db.prepare(
          "UPDATE missions SET state = ?2, reason = ?3, result = CASE WHEN ?4 = '' THEN "
          "result ELSE ?4 END, updated_at = " +
          std::string(kNow) + " WHERE id = ?1")
        .bind(1, mission)
        .bind(2, to_string(*state))
        .bind(3, reason)
        .bind(4, result)
        .run();
  }
  transaction.commit();
  return seq;
}

std::optional<MissionRow> MissionStore::get(std::int64_t mission) {
  Statement q =
      db_.prepare("SELECT " + std::string(kMissionColumns) + " FROM missions WHERE id = ?1");
  if (!q.bind(1, mission).step()) return std::nullopt;
  return read_mission(q);
}

std::vector<MissionRow> MissionStore::list(std::optional<MissionState> state, int limit,
                                           std::int64_t before_id) {
  Statement q = db_.prepare(
      "SELECT " + std::string(kMissionColumns) +
      " FROM missions WHERE (?1 = '' OR state = ?1) AND (?2 = 0 OR id < ?2) ORDER BY id DESC "
      "LIMIT ?3");
  q.bind(1, state ? to_string(*state) : std::string_view("")).bind(2, before_id).bind(3, limit);
  std::vector<MissionRow> rows;
  while (q.step()) rows.push_back(read_mission(q));
  return rows;
}

std::vector<MissionEventRow> MissionStore::events_after(std::int64_t after_seq,
                                                        std::optional<std::int64_t> mission,
                                                        int limit) {
  Statement q = db_.prepare(
      "SELECT seq, COALESCE(mission_id, 0), exploration_id, stamp, type, payload FROM "
      "mission_events WHERE seq > ?1 AND (?2 = 0 OR mission_id = ?2) ORDER BY seq LIMIT ?3");
  q.bind(1, after_seq).bind(2, mission.value_or(0)).bind(3, limit);
  std::vector<MissionEventRow> rows;
  while (q.step()) {
    MissionEventRow row{q.column_int64(0),  q.column_int64(1), std::nullopt,
                        q.column_double(3), q.column_text(4),  q.column_text(5)};
    if (!q.column_is_null(2)) row.exploration_id = q.column_int64(2);
    rows.push_back(std::move(row));
  }
  return rows;
}

std::optional<std::string> MissionStore::latest_probability_map(std::int64_t mission) {
  // Only replans and aborts carry a map (the controller's rule).
  return newest_member(mission, "$.probability_map",
                       {MissionEventKind::kReplan, MissionEventKind::kAborted});
}

std::optional<std::string> MissionStore::final_frame_jpeg(std::int64_t mission) {
  return newest_member(
      mission, "$.frame.jpeg",
      {MissionEventKind::kSucceeded, MissionEventKind::kCanceled, MissionEventKind::kAborted});
}

std::optional<std::string> MissionStore::newest_member(
    std::int64_t mission, std::string_view json_path,
    std::initializer_list<MissionEventKind> kinds) {
  // Few events carry the member at all: the kinds keep json_extract() off the rest.
  std::string placeholders;
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    placeholders += (i == 0 ? "?" : ", ?") + std::to_string(i + 3);
  }
  Statement q = db_.prepare(
      "SELECT json_extract(payload, ?2) FROM mission_events WHERE mission_id = ?1 AND type IN (" +
      placeholders + ") AND json_extract(payload, ?2) IS NOT NULL ORDER BY seq DESC LIMIT 1");
  q.bind(1, mission).bind(2, json_path);
  int index = 3;
  for (const MissionEventKind kind : kinds) q.bind(index++, to_string(kind));
  if (!q.step()) return std::nullopt;
  return q.column_text(0);
}

std::map<MissionState, int> MissionStore::count_by_state() {
  Statement q = db_.prepare("SELECT state, COUNT(*) FROM missions GROUP BY state");
  std::map<MissionState, int> counts;
  while (q.step()) counts[state_of(q.column_text(0))] = static_cast<int>(q.column_int64(1));
  return counts;
}

std::int64_t MissionStore::last_seq() {
  Statement q = db_.prepare("SELECT COALESCE(MAX(seq), 0) FROM mission_events");
  q.step();
  return q.column_int64(0);
}

int MissionStore::abort_unfinished(std::string_view reason, double stamp_s,
                                   std::string_view payload) {
  std::vector<MissionState> unfinished;
  std::string sql = "SELECT id FROM missions WHERE state IN (";
  for (const MissionState state : kMissionStates) {
    if (is_terminal(state)) continue;
    unfinished.push_back(state);
    sql += (unfinished.size() > 1 ? ", ?" : "?") + std::to_string(unfinished.size());
  }
  std::vector<std::int64_t> open;
  {
    Statement q = db_.prepare(sql + ")");  // The state index answers it.
    for (std::size_t i = 0; i < unfinished.size(); ++i) {
      q.bind(static_cast<int>(i + 1), to_string(unfinished[i]));
    }
    while (q.step()) open.push_back(q.column_int64(0));
  }
  for (const std::int64_t id : open) {
    append_event(id, stamp_s, MissionEventKind::kAborted, payload, MissionState::kAborted, reason);
  }
  return static_cast<int>(open.size());
}

}  // namespace vlpg
