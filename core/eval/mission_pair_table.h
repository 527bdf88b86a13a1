#ifndef VLPG_CORE_EVAL_MISSION_PAIR_TABLE_H_
#define VLPG_CORE_EVAL_MISSION_PAIR_TABLE_H_

#include <string>
#include <vector>

#include "core/eval/mean_interval.h"
#include "core/eval/mission_pair_runner.h"

namespace vlpg {

// One arm (upkeep on or off) of the mission pairs of one perturbation, each figure a mean over
// seeds of the per-seed mean over objects, with its 95% interval.
struct MissionPairSummary {
  std::string perturbation;
  bool upkeep = false;
  int pairs = 0;
  MeanInterval first_sae;  // Paper eq. 8.
  MeanInterval second_sae;
  MeanInterval second_success;         // Share of second missions that succeeded.
  MeanInterval second_replans;         // Local-search viewpoints.
  MeanInterval second_local_search_s;  // Simulated s.
  MeanInterval second_time_s;          // Simulated s.
  MeanInterval second_path_m;
  MeanInterval retired;          // Nodes the first mission's views retired.
  MeanInterval retired_showing;  // ... from whose pose the object is in view.
  int stale = 0;                 // Stale nodes (MissionPairRecord::stale), summed.
  int stale_retired = 0;
};

// The summaries of 'pairs' by perturbation (in order of first appearance), off before on.
std::vector<MissionPairSummary> summarize_pairs(const std::vector<MissionPairRecord>& pairs);

// A Markdown table of 'summaries', then one of the paired differences (upkeep on minus off, per
// seed) of the second missions.
std::string mission_pair_tables(const std::vector<MissionPairRecord>& pairs);

}  // namespace vlpg

#endif  // VLPG_CORE_EVAL_MISSION_PAIR_TABLE_H_
