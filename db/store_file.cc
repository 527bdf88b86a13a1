#include "db/store_file.h"

#include <system_error>

#include "db/db_error.h"
#include "db/migrations.h"

namespace vlpg {
namespace {

void create_parent_folders(const std::filesystem::path& path) {
  const std::filesystem::path parent = path.parent_path();
  if (parent.empty()) return;
  std::error_code error;
  std::filesystem::create_directories(parent, error);
  if (error) {
    throw DbError(DbErrorCode::kIo, "cannot create " + parent.string() + ": " + error.message());
  }
}

}  // namespace

Database open_writer(const std::filesystem::path& path, const GraphStoreOptions& options) {
  options.validate();
  create_parent_folders(path);
  DatabaseOptions db_options;
  db_options.busy_timeout_ms = options.busy_timeout_ms;
  db_options.mmap_size_bytes = options.mmap_size_bytes;
  db_options.log_open = options.log_open;
  Database db(path, db_options);
  migrate(db);
  return db;
}

StoreFile::StoreFile(const std::filesystem::path& path, const GraphStoreOptions& options)
    : db_(open_writer(path, options)), graphs_(db_), missions_(db_), explorations_(db_) {}

}  // namespace vlpg
