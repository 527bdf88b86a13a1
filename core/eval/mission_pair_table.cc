#include "core/eval/mission_pair_table.h"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <map>
#include <sstream>

namespace vlpg {
namespace {

using Value = std::function<double(const MissionPairRecord&)>;

std::vector<std::string> perturbations_of(const std::vector<MissionPairRecord>& pairs) {
  std::vector<std::string> out;
  for (const MissionPairRecord& p : pairs) {
    if (std::find(out.begin(), out.end(), p.first.perturbation) == out.end()) {
      out.push_back(p.first.perturbation);
    }
  }
  return out;
}

// mean_interval over seeds of the per-seed mean of 'value' over the pairs 'keep' selects.
MeanInterval over_seeds(const std::vector<MissionPairRecord>& pairs,
                        const std::function<bool(const MissionPairRecord&)>& keep,
                        const Value& value) {
  std::map<std::uint64_t, std::pair<double, int>> by_seed;
  for (const MissionPairRecord& p : pairs) {
    if (!keep(p)) continue;
    auto& [sum, n] = by_seed[p.first.seed];
    sum += value(p);
    ++n;
  }
  std::vector<double> per_seed;
  for (const auto& [seed, sum_n] : by_seed) per_seed.push_back(sum_n.first / sum_n.second);
  return mean_interval(per_seed);
}

std::string cell(const MeanInterval& m, int decimals) {
  char buffer[64];
  if (m.half_width) {
    std::snprintf(buffer, sizeof(buffer), "%.*f +- %.*f", decimals, m.mean, decimals,
                  *m.half_width);
  } else {
    std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, m.mean);
  }
  return buffer;
}

// Per seed, the mean over objects of 'value' with upkeep on minus the same with it off.
MeanInterval paired_difference(const std::vector<MissionPairRecord>& pairs,
                               const std::string& perturbation, const Value& value) {
  std::map<std::uint64_t, std::pair<double, int>> by_seed;
  for (const MissionPairRecord& p : pairs) {
    if (p.first.perturbation != perturbation) continue;
    auto& [sum, n] = by_seed[p.first.seed];
    sum += p.upkeep ? value(p) : -value(p);
    n += p.upkeep ? 1 : 0;
  }
  std::vector<double> per_seed;
  for (const auto& [seed, sum_n] : by_seed) {
    if (sum_n.second > 0) per_seed.push_back(sum_n.first / sum_n.second);
  }
  return mean_interval(per_seed);
}

}  // namespace

std::vector<MissionPairSummary> summarize_pairs(const std::vector<MissionPairRecord>& pairs) {
  std::vector<MissionPairSummary> out;
  for (const std::string& perturbation : perturbations_of(pairs)) {
    for (const bool upkeep : {false, true}) {
      const auto keep = [&](const MissionPairRecord& p) {
        return p.upkeep == upkeep && p.first.perturbation == perturbation;
      };
      MissionPairSummary s;
      s.perturbation = perturbation;
      s.upkeep = upkeep;
      for (const MissionPairRecord& p : pairs) {
        if (!keep(p)) continue;
        ++s.pairs;
        s.stale += p.stale;
        s.stale_retired += p.stale_retired;
      }
      if (s.pairs == 0) continue;
      const auto of = [&](const Value& value) { return over_seeds(pairs, keep, value); };
      s.first_sae = of([](const auto& p) { return p.first.sae_term; });
      s.second_sae = of([](const auto& p) { return p.second.sae_term; });
      s.second_success = of([](const auto& p) { return p.second.success ? 1.0 : 0.0; });
      s.second_replans = of([](const auto& p) { return static_cast<double>(p.second.replans); });
      s.second_local_search_s = of([](const auto& p) { return p.second.local_search_s; });
      s.second_time_s = of([](const auto& p) { return p.second.sim_time_s; });
      s.second_path_m = of([](const auto& p) { return p.second.path_length_m; });
      s.retired = of([](const auto& p) { return static_cast<double>(p.retired); });
      s.retired_showing = of([](const auto& p) { return static_cast<double>(p.retired_showing); });
      out.push_back(s);
    }
  }
  return out;
}

std::string mission_pair_tables(const std::vector<MissionPairRecord>& pairs) {
  std::ostringstream t;
  t << "| perturbation | upkeep | pairs | 1st SAE | 2nd SAE | 2nd success | 2nd replans | "
       "2nd local search s | 2nd time s | 2nd path m | retired | retired, object in view | "
       "stale retired |\n"
       "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const MissionPairSummary& s : summarize_pairs(pairs)) {
    t << "| " << s.perturbation << " | " << (s.upkeep ? "on" : "off") << " | " << s.pairs << " | "
      << cell(s.first_sae, 2) << " | " << cell(s.second_sae, 2) << " | "
      << cell(s.second_success, 2) << " | " << cell(s.second_replans, 1) << " | "
      << cell(s.second_local_search_s, 1) << " | " << cell(s.second_time_s, 1) << " | "
      << cell(s.second_path_m, 1) << " | " << cell(s.retired, 1) << " | "
      << cell(s.retired_showing, 1) << " | " << s.stale_retired << " / " << s.stale << " |\n";
  }
  t << "\nSecond mission, upkeep on minus off (paired by seed):\n\n"
       "| perturbation | time s | replans | local search s | path m | SAE |\n"
       "|---|---:|---:|---:|---:|---:|\n";
  for (const std::string& perturbation : perturbations_of(pairs)) {
    const auto diff = [&](const Value& value) {
      return paired_difference(pairs, perturbation, value);
    };
    t << "| " << perturbation << " | "
      << cell(diff([](const auto& p) { return p.second.sim_time_s; }), 1) << " | "
      << cell(diff([](const auto& p) { return static_cast<double>(p.second.replans); }), 1) << " | "
      << cell(diff([](const auto& p) { return p.second.local_search_s; }), 1) << " | "
      << cell(diff([](const auto& p) { return p.second.path_length_m; }), 1) << " | "
      << cell(diff([](const auto& p) { return p.second.sae_term; }), 2) << " |\n";
  }
  return t.str();
}

}  // namespace vlpg
