#ifndef VLPG_TESTS_DB_DB_TEST_UTIL_H_
#define VLPG_TESTS_DB_DB_TEST_UTIL_H_

#include <gtest/gtest.h>
#include <stdlib.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "db/graph_store.h"

namespace vlpg::testing {

// A fresh, uniquely named folder under the system temp dir, removed with its contents.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "vlpg-db-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) ADD_FAILURE() << "mkdtemp failed for " << pattern;
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path file(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

// A deterministic, non-zero pseudo-random embedding for node 'id' (values in [-1, 1)).
inline std::vector<float> embedding_for(std::int64_t id, int dim) {
  std::uint64_t state = static_cast<std::uint64_t>(id) * 0x9E3779B97F4A7C15ull + 0x1234567ull;
  std::vector<float> values(static_cast<std::size_t>(dim));
  for (float& v : values) {
    state ^= state >> 33;
    state *= 0xff51afd7ed558ccdull;
    state ^= state >> 29;
    v = static_cast<float>(static_cast<double>(state >> 40) / double(1ull << 23) - 1.0);
  }
  values[0] = 0.5f;  // Never all zero.
  return values;
}

inline Node node_at(std::int64_t id) {
  const double t = static_cast<double>(id);
  return Node{id, 1000.0 + t, Pose2{0.25 * t, -0.5 * t, 0.001 * t}};
}

inline GraphStoreOptions quiet() {
  GraphStoreOptions options;
  options.log_open = false;
  return options;
}

// A write connection that does not log its "opened" line.
inline DatabaseOptions quiet_writer() {
  DatabaseOptions options;
  options.log_open = false;
  return options;
}

}  // namespace vlpg::testing

#endif  // VLPG_TESTS_DB_DB_TEST_UTIL_H_
