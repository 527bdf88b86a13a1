#ifndef VLPG_CORE_EVAL_SUITE_STATISTICS_H_
#define VLPG_CORE_EVAL_SUITE_STATISTICS_H_

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/eval/episode_record.h"
#include "core/eval/mean_interval.h"

namespace vlpg {

// A method's result over a suite of worlds: each world's episodes (of the group) give one SAE
// (paper eq. 8) and one success fraction; the mean and 95% Student-t interval are over those
// per-world values, n_worlds - 1 dof, so a world counts once however many episodes it ran.
struct SuiteSummary {
  std::string method;
  std::string group;  // Empty for all of the method's episodes.
  int worlds = 0;
  int episodes = 0;
  MeanInterval sae;
  MeanInterval success_rate;
};

// The group an episode belongs to, or nullopt to leave it out.
using EpisodeGroup = std::function<std::optional<std::string>(const EpisodeRecord&)>;

// One summary per (method, group) present, methods in ordered_methods() order, groups in the
// order they first appear; 'group_of' unset puts every episode in group "".
std::vector<SuiteSummary> summarize_over_worlds(const std::vector<EpisodeRecord>& records,
                                                const EpisodeGroup& group_of = {});

// Each world's SAE of 'method' (over its episodes), by world in first-appearance order.
std::vector<std::pair<std::string, double>> sae_per_world(const std::vector<EpisodeRecord>& records,
                                                          const std::string& method);

}  // namespace vlpg

#endif  // VLPG_CORE_EVAL_SUITE_STATISTICS_H_
