#ifndef VLPG_SERVER_CLI_EVAL_OUTPUT_H_
#define VLPG_SERVER_CLI_EVAL_OUTPUT_H_

#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/eval/episode_record.h"
#include "core/eval/eval_figures.h"
#include "core/sim/world.h"

namespace vlpg::server {

// An episode record or JSON-lines file that could not be read or written: names the file, the
// 1-based line (0: none) and the JSON field at fault.
class EvalFileError : public std::runtime_error {
 public:
  EvalFileError(std::filesystem::path file, int line, std::string field,
                const std::string& message);
  const std::filesystem::path& file() const { return file_; }
  int line() const { return line_; }
  const std::string& field() const { return field_; }
  const std::string& message() const { return message_; }

 private:
  std::filesystem::path file_;
  int line_;
  std::string field_;
  std::string message_;
};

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

struct EvalReportOptions {
  std::vector<std::string> commands;  // Command lines that produced (or regenerate) the report.
  bool write_jsonl = true;            // Off when regenerating from an existing episodes.jsonl.
  EpisodeJsonOptions jsonl;
  int max_grid_tiles = 12;       // Tiles of figures/<method>.png, one per object, >= 1.
  int max_episode_figures = 20;  // figures/<method>_<object>_<perturbation>_<seed>.png, >= 0.
  GridFigureOptions grid;        // How the figures are drawn.
};

// What write_eval_report wrote.
struct EvalReportFiles {
  std::filesystem::path jsonl;   // Empty when not written.
  std::filesystem::path report;  // report.md.
  std::vector<std::filesystem::path> figures;
};

// Writes into 'out_dir' (created if missing): episodes.jsonl, report.md (a header with worlds,
// methods, objects, perturbations, seeds, episode count and 'options.commands', then the summary,
// paper Tables I and II and the per-perturbation SAE table) and PNG figures drawn on 'world':
// per method a grid with one episode per object (nominal and lowest seed preferred), and a bounded
// number of single episodes (taken round-robin over methods, failures first). Throws
// EvalFileError when a file cannot be written, std::invalid_argument on empty 'records' or bad
// options.
EvalReportFiles write_eval_report(const std::vector<EpisodeRecord>& records, const World& world,
                                  const std::filesystem::path& out_dir,
                                  const EvalReportOptions& options = {});

}  // namespace vlpg::server

#endif  // VLPG_SERVER_CLI_EVAL_OUTPUT_H_
