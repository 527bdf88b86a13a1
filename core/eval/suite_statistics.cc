#include "core/eval/suite_statistics.h"

#include <algorithm>
#include <map>

#include "core/eval/eval_labels.h"
#include "core/eval/sae.h"

namespace vlpg {
namespace {

std::vector<std::string> worlds_in_order(const std::vector<EpisodeRecord>& records) {
  std::vector<std::string> worlds;
  for (const EpisodeRecord& r : records) {
    if (std::find(worlds.begin(), worlds.end(), r.world) == worlds.end()) worlds.push_back(r.world);
  }
  return worlds;
}

SuiteSummary summary_of(const std::string& method, const std::string& group,
                        const std::vector<EpisodeRecord>& episodes) {
  std::map<std::string, std::vector<EpisodeRecord>> by_world;
  for (const EpisodeRecord& r : episodes) by_world[r.world].push_back(r);
  std::vector<double> sae_values;
  std::vector<double> success_values;
  for (const auto& [world, records] : by_world) {
    sae_values.push_back(sae(records));
    double successes = 0.0;
    for (const EpisodeRecord& r : records) successes += r.success ? 1.0 : 0.0;
    success_values.push_back(successes / static_cast<double>(records.size()));
  }
  return {method,
          group,
          static_cast<int>(by_world.size()),
          static_cast<int>(episodes.size()),
          mean_interval(sae_values),
          mean_interval(success_values)};
}

}  // namespace

std::vector<SuiteSummary> summarize_over_worlds(const std::vector<EpisodeRecord>& records,
                                                const EpisodeGroup& group_of) {
  std::vector<std::string> groups;
  std::map<std::pair<std::string, std::string>, std::vector<EpisodeRecord>> grouped;
  for (const EpisodeRecord& r : records) {
    const std::optional<std::string> group = group_of ? group_of(r) : std::string();
    if (!group) continue;
    if (std::find(groups.begin(), groups.end(), *group) == groups.end()) groups.push_back(*group);
    grouped[{r.method, *group}].push_back(r);
  }
  std::vector<SuiteSummary> out;
  for (const std::string& method : ordered_methods(records)) {
    for (const std::string& group : groups) {
      const auto it = grouped.find({method, group});
      if (it != grouped.end()) out.push_back(summary_of(method, group, it->second));
    }
  }
  return out;
}

std::vector<std::pair<std::string, double>> sae_per_world(const std::vector<EpisodeRecord>& records,
                                                          const std::string& method) {
  std::vector<std::pair<std::string, double>> out;
  for (const std::string& world : worlds_in_order(records)) {
    std::vector<EpisodeRecord> of_world;
    for (const EpisodeRecord& r : records) {
      if (r.world == world && r.method == method) of_world.push_back(r);
    }
    if (!of_world.empty()) out.push_back({world, sae(of_world)});
  }
  return out;
}

}  // namespace vlpg
