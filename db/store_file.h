#ifndef VLPG_DB_STORE_FILE_H_
#define VLPG_DB_STORE_FILE_H_

#include <filesystem>

#include "db/database.h"
#include "db/exploration_store.h"
#include "db/graph_store.h"
#include "db/mission_store.h"

namespace vlpg {

// Creates 'path' (and its folders) when missing, opens its write connection and migrates the
// schema. Throws DbError kIo / kMigration.
Database open_writer(const std::filesystem::path& path, const GraphStoreOptions& options);

// The SQLite file of a home, opened once: the owner of its single write connection (every
// write and checkpoint goes through it: SQLite 3.40.1's WAL-reset caveat, docs/architecture.md
// "Storage"), which hands out the stores over it, the graphs and maps, the missions and the
// explorations. Not thread-safe: the caller serializes every use of the file.
class StoreFile {
 public:
  explicit StoreFile(const std::filesystem::path& path, const GraphStoreOptions& options = {});
  StoreFile(const StoreFile&) = delete;
  StoreFile& operator=(const StoreFile&) = delete;

  const std::filesystem::path& path() const { return db_.path(); }
  GraphStore& graphs() { return graphs_; }
  MissionStore& missions() { return missions_; }
  ExplorationStore& explorations() { return explorations_; }
  // wal_checkpoint(TRUNCATE) on the writer; false when a reader kept it from completing.
  bool checkpoint() { return db_.checkpoint(); }

 private:
  Database db_;
  GraphStore graphs_;
  MissionStore missions_;
  ExplorationStore explorations_;
};

}  // namespace vlpg

#endif  // VLPG_DB_STORE_FILE_H_
