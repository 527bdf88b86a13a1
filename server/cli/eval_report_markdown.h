#ifndef VLPG_SERVER_CLI_EVAL_REPORT_MARKDOWN_H_
#define VLPG_SERVER_CLI_EVAL_REPORT_MARKDOWN_H_

#include <string>
#include <vector>

#include "core/eval/episode_record.h"

namespace vlpg::server {

// report.md of an evaluation: a header with worlds, methods, objects, perturbations, seeds,
// episode count and the 'commands' that produced it, then the summary, paper Tables I and II,
// the per-perturbation SAE table and the 'grid_figures' (paths relative to report.md); a list of
// the 'skipped_objects' ("<object>: <why>") after the header when there are any.
std::string eval_report_markdown(const std::vector<EpisodeRecord>& records,
                                 const std::vector<std::string>& commands,
                                 const std::vector<std::string>& grid_figures,
                                 const std::vector<std::string>& skipped_objects = {});

}  // namespace vlpg::server

#endif  // VLPG_SERVER_CLI_EVAL_REPORT_MARKDOWN_H_
