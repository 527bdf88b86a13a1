#include "db/exploration_store.h"

#include "db/db_error.h"
#include "db/statement.h"
#include "db/transaction.h"

namespace vlpg {
namespace {

constexpr std::string_view kNow = "strftime('%Y-%m-%dT%H:%M:%fZ', 'now')";
constexpr std::string_view kColumns =
    "id, site_id, state, reason, bounds, progress, result, created_at, "
    "COALESCE(started_at, ''), COALESCE(ended_at, '')";

ExplorationRow read_row(const Statement& q) {
  ExplorationRow row;
  row.id = q.column_int64(0);
  row.site = SiteId{q.column_int64(1)};
  const std::string state = q.column_text(2);
  const std::optional<MissionState> parsed = mission_state_named(state);
  if (!parsed) throw DbError(DbErrorCode::kCorruptRow, "unknown exploration state '" + state + "'");
  row.state = *parsed;
  row.reason = q.column_text(3);
  row.bounds = q.column_text(4);
  row.progress = q.column_text(5);
  row.result = q.column_text(6);
  row.created_at = q.column_text(7);
  row.started_at = q.column_text(8);
  row.ended_at = q.column_text(9);
  return row;
}

std::int64_t insert_event(Database& db, std::int64_t exploration, double stamp_s,
                          std::string_view type, std::string_view payload) {
  db.prepare(
        "INSERT INTO mission_events(exploration_id, stamp, type, payload) VALUES (?1, ?2, ?3, "
        "?4)")
      .bind(1, exploration)
      .bind(2, stamp_s)
      .bind(3, type)
      .bind(4, payload)
      .run();
  return db.last_insert_rowid();
}

}  // namespace

std::int64_t ExplorationStore::create(SiteId site, std::string_view bounds, double stamp_s,
                                      std::string_view event_payload) {
  Database& db = db_;
  Transaction transaction(db);
  Statement exists = db.prepare("SELECT 1 FROM sites WHERE id = ?1");
  if (!exists.bind(1, site.value).step()) {
    throw DbError(DbErrorCode::kUnknownSite, "no site " + std::to_string(site.value));
  }
  db.prepare("INSERT INTO explorations(site_id, state, bounds) VALUES (?1, ?2, ?3)")
      .bind(1, site.value)
      .bind(2, to_string(MissionState::kAccepted))
      .bind(3, bounds)
      .run();
  const std::int64_t id = db.last_insert_rowid();
  insert_event(db, id, stamp_s, to_string(MissionState::kAccepted), event_payload);
  transaction.commit();
  return id;
}

std::int64_t ExplorationStore::append_event(std::int64_t exploration, double stamp_s,
                                            std::string_view type, std::string_view payload,
                                            std::optional<MissionState> state,
                                            std::string_view reason, std::string_view result) {
  Database& db = db_;
  Transaction transaction(db);
  Statement exists = db.prepare("SELECT 1 FROM explorations WHERE id = ?1");
  if (!exists.bind(1, exploration).step()) {
    throw DbError(DbErrorCode::kUnknownExploration,
                  "no exploration " + std::to_string(exploration));
  }
  const std::int64_t seq = insert_event(db, exploration, stamp_s, type, payload);
  if (state) {
    const std::string now(kNow);
    db.prepare(
          "UPDATE explorations SET state = ?2, reason = ?3, result = CASE WHEN ?4 = '' THEN "
          "result ELSE ?4 END, started_at = CASE WHEN ?2 = 'executing' AND started_at IS "
          "NULL THEN " +
          now + " ELSE started_at END, ended_at = CASE WHEN ?5 THEN " + now +
          " ELSE ended_at END, updated_at = " + now + " WHERE id = ?1")
        .bind(1, exploration)
        .bind(2, to_string(*state))
        .bind(3, reason)
        .bind(4, result)
        .bind(5, static_cast<std::int64_t>(is_terminal(*state) ? 1 : 0))
        .run();
  }
  transaction.commit();
  return seq;
}

void ExplorationStore::set_progress(std::int64_t exploration, std::string_view progress) {
  db_.prepare("UPDATE explorations SET progress = ?2, updated_at = " + std::string(kNow) +
              " WHERE id = ?1")
      .bind(1, exploration)
      .bind(2, progress)
      .run();
}

std::optional<ExplorationRow> ExplorationStore::get(std::int64_t exploration) {
  Statement q = db_.prepare("SELECT " + std::string(kColumns) + " FROM explorations WHERE id = ?1");
  if (!q.bind(1, exploration).step()) return std::nullopt;
  return read_row(q);
}

std::vector<ExplorationRow> ExplorationStore::list(std::optional<MissionState> state, int limit,
                                                   std::int64_t before_id) {
  Statement q = db_.prepare(
      "SELECT " + std::string(kColumns) +
      " FROM explorations WHERE (?1 = '' OR state = ?1) AND (?2 = 0 OR id < ?2) ORDER BY id "
      "DESC LIMIT ?3");
  q.bind(1, state ? to_string(*state) : std::string_view("")).bind(2, before_id).bind(3, limit);
  std::vector<ExplorationRow> rows;
  while (q.step()) rows.push_back(read_row(q));
  return rows;
}

std::int64_t ExplorationStore::last_seq() {
  Statement q = db_.prepare("SELECT COALESCE(MAX(seq), 0) FROM mission_events");
  q.step();
  return q.column_int64(0);
}

std::map<MissionState, int> ExplorationStore::count_by_state() {
  Statement q = db_.prepare("SELECT state, COUNT(*) FROM explorations GROUP BY state");
  std::map<MissionState, int> counts;
  while (q.step()) {
    const std::optional<MissionState> state = mission_state_named(q.column_text(0));
    if (state) counts[*state] = static_cast<int>(q.column_int64(1));
  }
  return counts;
}

int ExplorationStore::abort_unfinished(std::string_view reason, double stamp_s,
                                       std::string_view payload) {
  std::vector<std::int64_t> open;
  {
    Statement q = db_.prepare(
        "SELECT id FROM explorations WHERE state IN ('accepted', 'executing', 'canceling')");
    while (q.step()) open.push_back(q.column_int64(0));
  }
  for (const std::int64_t id : open) {
    append_event(id, stamp_s, to_string(MissionState::kAborted), payload, MissionState::kAborted,
                 reason);
  }
  return static_cast<int>(open.size());
}

}  // namespace vlpg
