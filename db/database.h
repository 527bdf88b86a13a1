#ifndef VLPG_DB_DATABASE_H_
#define VLPG_DB_DATABASE_H_

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "db/statement.h"

struct sqlite3;

namespace vlpg {

struct DatabaseOptions {
  // Open with SQLITE_OPEN_READONLY: no writes, no checkpoints (SQLite 3.40.1's WAL-reset bug
  // means every write and checkpoint must go through the one writer; docs/architecture.md,
  // "Storage").
  bool read_only = false;
  // Writer only: create the file (not its folders) when it does not exist.
  bool create_if_missing = true;
  // Milliseconds a statement waits for another connection's lock before failing (>= 0).
  int busy_timeout_ms = 5000;
  // Bytes of the file SQLite may read through mmap instead of pread (0 = off, >= 0). Large
  // graph loads then skip a system call and a copy per page.
  std::int64_t mmap_size_bytes = 256LL << 20;
  // Write one line naming the path and sqlite3_libversion() to std::clog when opened.
  bool log_open = true;

  // Throws std::invalid_argument naming the field when a value is out of range.
  void validate() const;
};

// One RAII SQLite connection. A writer is opened in WAL mode with synchronous=FULL and
// foreign keys on; there must be only one writer per file (the caller's contract).
class Database {
 public:
  // Throws DbError kIo when the file cannot be opened or configured.
  Database(const std::filesystem::path& path, const DatabaseOptions& options);
  ~Database();
  Database(Database&& other) noexcept;
  Database& operator=(Database&& other) noexcept;
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  // The linked library's version string, e.g. "3.40.1".
  static std::string_view sqlite_version();

  const std::filesystem::path& path() const { return path_; }
  bool read_only() const { return read_only_; }
  sqlite3* handle() { return db_; }

  // Runs one or more ';'-separated statements that return no rows needed by the caller.
  void exec(std::string_view sql);
  Statement prepare(std::string_view sql) { return Statement(db_, sql); }
  std::int64_t last_insert_rowid() const;
  // Rows changed by the last INSERT/UPDATE/DELETE.
  std::int64_t changes() const;
  bool in_transaction() const;

  // Copies the WAL into the database file and truncates it (wal_checkpoint(TRUNCATE)).
  // Returns false when a reader kept it from completing. Throws DbError kReadOnly on a reader.
  bool checkpoint();

 private:
  void configure_writer();
  void configure_reader();

  std::filesystem::path path_;
  bool read_only_ = false;
  sqlite3* db_ = nullptr;
};

}  // namespace vlpg

#endif  // VLPG_DB_DATABASE_H_
