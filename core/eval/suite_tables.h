#ifndef VLPG_CORE_EVAL_SUITE_TABLES_H_
#define VLPG_CORE_EVAL_SUITE_TABLES_H_

#include <string>
#include <vector>

#include "core/eval/episode_record.h"
#include "core/eval/suite_statistics.h"

namespace vlpg {

// Markdown tables of an evaluation over a suite of worlds (summarize_over_worlds()); methods
// in ordered_methods() order with method_display_name() headers; "" for no records.

// One row per method: worlds, episodes, SAE and success rate with 95% intervals over worlds.
std::string suite_summary_table(const std::vector<EpisodeRecord>& records);

// Rows 'groups' (in that order) x methods: SAE with its interval over worlds and, in brackets,
// the number of worlds; "-" where a method has no episode of the group.
std::string suite_group_table(const std::string& first_header,
                              const std::vector<std::string>& groups,
                              const std::vector<SuiteSummary>& summaries,
                              const std::vector<std::string>& methods);

// One row per world: its SAE per method.
std::string suite_world_table(const std::vector<EpisodeRecord>& records);

}  // namespace vlpg

#endif  // VLPG_CORE_EVAL_SUITE_TABLES_H_
