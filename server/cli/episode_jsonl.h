#ifndef VLPG_SERVER_CLI_EPISODE_JSONL_H_
#define VLPG_SERVER_CLI_EPISODE_JSONL_H_

#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/eval/episode_record.h"
#include "server/cli/eval_file_error.h"

namespace vlpg::server {

struct EpisodeJsonOptions {
  int trajectory_stride = 1;            // Keep every n-th trajectory pose (and the last), >= 1.
  bool include_probability_map = true;  // Write EpisodeRecord::probability_map.
  // Decimals kept of each p_l (a 6 m map has 14400 cells: ~60 kB at 3, ~270 kB exact), or -1
  // for the exact float, in [-1, 9]. Only figures read p_l back.
  int probability_decimals = 3;

  // Throws std::invalid_argument naming the first field that is out of its range.
  void validate() const;
};

// One EpisodeRecord as a JSON object: every field under its own name, poses as [x, y, theta],
// unset optionals as null; round-trips exactly except p_l beyond options.probability_decimals.
// Throws std::invalid_argument if 'options' does not validate.
nlohmann::json episode_to_json(const EpisodeRecord& record, const EpisodeJsonOptions& options = {});

// The inverse of episode_to_json: every field is required (optionals may be null) and unknown
// keys are rejected. Throws EvalFileError (no file, line 0) naming the field at fault.
EpisodeRecord episode_from_json(const nlohmann::json& object);

// Writes 'records' to 'path' as JSON lines (one episode per line), replacing the file.
void write_episodes_jsonl(const std::vector<EpisodeRecord>& records,
                          const std::filesystem::path& path,
                          const EpisodeJsonOptions& options = {});
// Reads a file written by write_episodes_jsonl; blank lines are skipped. Throws EvalFileError.
std::vector<EpisodeRecord> read_episodes_jsonl(const std::filesystem::path& path);

}  // namespace vlpg::server

#endif  // VLPG_SERVER_CLI_EPISODE_JSONL_H_
