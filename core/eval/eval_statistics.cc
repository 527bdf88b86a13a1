#include "core/eval/eval_statistics.h"

#include <functional>
#include <map>
#include <stdexcept>

#include "core/eval/eval_labels.h"
#include "core/eval/sae.h"

namespace vlpg {
namespace {

using Episodes = std::vector<const EpisodeRecord*>;
using PerSeed = std::map<std::uint64_t, Episodes>;

PerSeed split_by_seed(const std::vector<EpisodeRecord>& records) {
  PerSeed by_seed;
  for (const EpisodeRecord& r : records) by_seed[r.seed].push_back(&r);
  return by_seed;
}

// mean_interval over seeds of the per-seed mean of 'value'.
MeanInterval over_seeds(const PerSeed& by_seed,
                        const std::function<double(const EpisodeRecord&)>& value) {
  std::vector<double> per_seed;
  for (const auto& entry : by_seed) {
    double sum = 0.0;
    for (const EpisodeRecord* r : entry.second) sum += value(*r);
    per_seed.push_back(sum / static_cast<double>(entry.second.size()));
  }
  return mean_interval(per_seed);
}

// The mean of 'value' over the records for which it is set, or nullopt.
std::optional<double> mean_where_set(
    const std::vector<EpisodeRecord>& records,
    const std::function<std::optional<double>(const EpisodeRecord&)>& value) {
  double sum = 0.0;
  int n = 0;
  for (const EpisodeRecord& r : records) {
    if (const std::optional<double> v = value(r)) {
      sum += *v;
      ++n;
    }
  }
  if (n == 0) return std::nullopt;
  return sum / n;
}

template <typename Field>
std::vector<EvalSummary> summarize_by(const std::vector<EpisodeRecord>& records,
                                      const std::vector<std::string>& groups, Field field) {
  std::vector<EvalSummary> out;
  for (const std::string& method : ordered_methods(records)) {
    for (const std::string& group : groups) {
      std::vector<EpisodeRecord> subset;
      for (const EpisodeRecord& r : records) {
        if (r.method == method && field(r) == group) subset.push_back(r);
      }
      if (!subset.empty()) out.push_back(summarize(subset, method, group));
    }
  }
  return out;
}

}  // namespace

EvalSummary summarize(const std::vector<EpisodeRecord>& records, const std::string& method,
                      const std::string& group) {
  if (records.empty()) {
    throw std::invalid_argument("summarize: no episode records for method '" + method +
                                "' group '" + group + "'");
  }
  const PerSeed by_seed = split_by_seed(records);
  EvalSummary s;
  s.method = method;
  s.group = group;
  s.episodes = static_cast<int>(records.size());
  s.seeds = static_cast<int>(by_seed.size());
  s.sae = over_seeds(
      by_seed, [](const EpisodeRecord& r) { return sae_term(r.success, r.angular_error_deg); });
  s.success_rate =
      over_seeds(by_seed, [](const EpisodeRecord& r) { return r.success ? 1.0 : 0.0; });
  s.path_length_m = over_seeds(by_seed, [](const EpisodeRecord& r) { return r.path_length_m; });
  s.sim_time_s = over_seeds(by_seed, [](const EpisodeRecord& r) { return r.sim_time_s; });
  s.replans =
      over_seeds(by_seed, [](const EpisodeRecord& r) { return static_cast<double>(r.replans); });
  s.clusters_tried = over_seeds(
      by_seed, [](const EpisodeRecord& r) { return static_cast<double>(r.clusters_tried); });
  s.pixel_error_px =
      mean_where_set(records, [](const EpisodeRecord& r) { return r.pixel_error_px; });
  s.angular_error_deg = mean_where_set(records, [](const EpisodeRecord& r) {
    return r.success ? std::optional<double>(r.angular_error_deg) : std::nullopt;
  });
  return s;
}

std::vector<EvalSummary> summarize_by_method(const std::vector<EpisodeRecord>& records) {
  return summarize_by(records, {""}, [](const EpisodeRecord&) { return std::string(); });
}

std::vector<EvalSummary> summarize_by_method_and_object(const std::vector<EpisodeRecord>& records) {
  return summarize_by(records, ordered_objects(records),
                      [](const EpisodeRecord& r) { return r.object; });
}

std::vector<EvalSummary> summarize_by_method_and_perturbation(
    const std::vector<EpisodeRecord>& records) {
  return summarize_by(records, ordered_perturbations(records),
                      [](const EpisodeRecord& r) { return r.perturbation; });
}

const EvalSummary* find_summary(const std::vector<EvalSummary>& summaries,
                                const std::string& method, const std::string& group) {
  for (const EvalSummary& s : summaries) {
    if (s.method == method && s.group == group) return &s;
  }
  return nullptr;
}

}  // namespace vlpg
