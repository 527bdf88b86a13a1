#ifndef VLPG_SERVER_CLI_EVAL_REPORT_FIGURES_H_
#define VLPG_SERVER_CLI_EVAL_REPORT_FIGURES_H_

#include <filesystem>
#include <string>
#include <vector>

#include "core/eval/episode_record.h"
#include "core/eval/eval_figures.h"
#include "core/sim/world.h"

namespace vlpg::server {

// The PNG figures of an evaluation report.
struct EvalFigureFiles {
  std::vector<std::string> grids;            // "figures/<method>.png", one per method.
  std::vector<std::filesystem::path> files;  // Every figure written, the grids first.
};

// Writes into 'out_dir'/figures (which must exist) figures drawn on 'world': per method a grid
// with one episode per object (nominal and lowest seed preferred), at most 'max_grid_tiles', and
// at most 'max_episode_figures' single episodes,
// figures/<method>_<object>_<perturbation>_<seed>.png (taken round-robin over methods, failures
// first). Throws EvalFileError when a file cannot be written.
EvalFigureFiles write_eval_figures(const std::vector<EpisodeRecord>& records, const World& world,
                                   const std::filesystem::path& out_dir, int max_grid_tiles,
                                   int max_episode_figures, const GridFigureOptions& grid);

}  // namespace vlpg::server

#endif  // VLPG_SERVER_CLI_EVAL_REPORT_FIGURES_H_
