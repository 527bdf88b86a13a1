#ifndef VLPG_CORE_EVAL_EVAL_STATISTICS_H_
#define VLPG_CORE_EVAL_EVAL_STATISTICS_H_

#include <optional>
#include <string>
#include <vector>

#include "core/eval/episode_record.h"
#include "core/eval/mean_interval.h"

namespace vlpg {

// The metrics of a group of episodes (paper Sec. V). Every MeanInterval is over seeds: the
// episodes of each seed are aggregated first (SAE of eq. 8, success fraction, or a mean), then
// the per-seed values give a mean and a 95% Student-t interval with n_seeds - 1 dof.
struct EvalSummary {
  std::string method;  // The group's method.
  std::string group;   // The object or perturbation grouped by; empty for a whole method.
  int episodes = 0;
  int seeds = 0;
  MeanInterval sae;             // Paper eq. 8, in [0, 1].
  MeanInterval success_rate;    // Fraction of successful episodes, in [0, 1].
  MeanInterval path_length_m;   // m.
  MeanInterval sim_time_s;      // Simulated s.
  MeanInterval replans;         // Local-search viewpoints per episode.
  MeanInterval clusters_tried;  // VLPG clusters visited per episode.
  // Mean |bbox centre - W/2| over the episodes with a detection at the end (paper Table I), px.
  std::optional<double> pixel_error_px;
  // Mean angular error over the successful episodes (paper Table II), degrees.
  std::optional<double> angular_error_deg;
};

// Summarizes 'records' as one group labelled 'method' and 'group'. Throws std::invalid_argument
// if 'records' is empty.
EvalSummary summarize(const std::vector<EpisodeRecord>& records, const std::string& method = "",
                      const std::string& group = "");

// One summary per method, in ordered_methods() order.
std::vector<EvalSummary> summarize_by_method(const std::vector<EpisodeRecord>& records);
// One summary per (method, object) present, methods in order, objects in ordered_objects() order.
std::vector<EvalSummary> summarize_by_method_and_object(const std::vector<EpisodeRecord>& records);
// One summary per (method, perturbation) present, perturbations in ordered_perturbations() order.
std::vector<EvalSummary> summarize_by_method_and_perturbation(
    const std::vector<EpisodeRecord>& records);

// The summary of 'method' and 'group' in 'summaries', or nullptr.
const EvalSummary* find_summary(const std::vector<EvalSummary>& summaries,
                                const std::string& method, const std::string& group = "");

}  // namespace vlpg

#endif  // VLPG_CORE_EVAL_EVAL_STATISTICS_H_
