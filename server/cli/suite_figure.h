#ifndef VLPG_SERVER_CLI_SUITE_FIGURE_H_
#define VLPG_SERVER_CLI_SUITE_FIGURE_H_

#include <filesystem>
#include <string>
#include <vector>

#include "core/eval/suite_statistics.h"

namespace vlpg::server {

// A bar chart of SAE over worlds: one cluster of bars (one per method, in 'methods' order) per
// group of 'groups' (e.g. "all", "small", ..., "high"), each bar the mean of 'summaries' with
// its 95% interval as a whisker; written as a PNG to 'path'. Throws EvalFileError when the
// file cannot be written.
void write_suite_figure(const std::vector<SuiteSummary>& summaries,
                        const std::vector<std::string>& groups,
                        const std::vector<std::string>& methods, const std::filesystem::path& path);

}  // namespace vlpg::server

#endif  // VLPG_SERVER_CLI_SUITE_FIGURE_H_
