#ifndef VLPG_SERVER_CLI_EVAL_OUTPUT_H_
#define VLPG_SERVER_CLI_EVAL_OUTPUT_H_

#include <filesystem>
#include <string>
#include <vector>

#include "core/eval/episode_record.h"
#include "core/eval/eval_figures.h"
#include "core/sim/world.h"
#include "server/cli/episode_jsonl.h"

namespace vlpg::server {

struct EvalReportOptions {
  std::vector<std::string> commands;  // Command lines that produced (or regenerate) the report.
  // Objects not evaluated, each "<object>: <why>" (no reachable pose sees them).
  std::vector<std::string> skipped_objects;
  bool write_jsonl = true;  // Off when regenerating from an existing episodes.jsonl.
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
