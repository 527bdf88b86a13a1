#include "server/cli/eval_output.h"

#include <fstream>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "server/cli/eval_report_figures.h"
#include "server/cli/eval_report_markdown.h"

namespace vlpg::server {

EvalReportFiles write_eval_report(const std::vector<EpisodeRecord>& records, const World& world,
                                  const std::filesystem::path& out_dir,
                                  const EvalReportOptions& options) {
  if (records.empty()) throw std::invalid_argument("write_eval_report: no episode records");
  if (options.max_grid_tiles < 1 || options.max_episode_figures < 0) {
    throw std::invalid_argument(
        "EvalReportOptions: max_grid_tiles must be >= 1 and "
        "max_episode_figures >= 0");
  }
  options.grid.validate();
  std::error_code ec;
  std::filesystem::create_directories(out_dir / "figures", ec);
  if (ec)
    throw EvalFileError(out_dir / "figures", 0, "(folder)", "cannot be created: " + ec.message());
  EvalReportFiles files;
  if (options.write_jsonl) {
    files.jsonl = out_dir / "episodes.jsonl";
    write_episodes_jsonl(records, files.jsonl, options.jsonl);
  }
  EvalFigureFiles figures = write_eval_figures(records, world, out_dir, options.max_grid_tiles,
                                               options.max_episode_figures, options.grid);
  files.figures = std::move(figures.files);
  files.report = out_dir / "report.md";
  std::ofstream out(files.report, std::ios::trunc);
  out << eval_report_markdown(records, options.commands, figures.grids, options.skipped_objects);
  out.flush();
  if (!out) throw EvalFileError(files.report, 0, "(file)", "could not be written");
  return files;
}

}  // namespace vlpg::server
