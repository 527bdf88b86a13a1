#ifndef VLPG_CORE_EVAL_EVAL_LABELS_H_
#define VLPG_CORE_EVAL_EVAL_LABELS_H_

#include <string>
#include <string_view>
#include <vector>

#include "core/eval/episode_record.h"

namespace vlpg {

// The distinct methods of 'records' in the paper's order (frontier, vlpg, vlpg_centering,
// vlpg_nav, vlpg_nav_fallback), any others after them alphabetically.
std::vector<std::string> ordered_methods(const std::vector<EpisodeRecord>& records);

// The distinct perturbations of 'records': nominal, occluded, displaced, localization_noise,
// random_start, any others after them alphabetically.
std::vector<std::string> ordered_perturbations(const std::vector<EpisodeRecord>& records);

// The distinct objects of 'records' in the order they first appear (the runner's order).
std::vector<std::string> ordered_objects(const std::vector<EpisodeRecord>& records);

// A column header like the paper's: "vlpg" -> "VLPG (Baseline 2)"; unknown methods as given.
std::string method_display_name(std::string_view method);

// An object phrase as a table row: "bedside lamp" -> "Bedside Lamp".
std::string object_display_name(std::string_view object);

}  // namespace vlpg

#endif  // VLPG_CORE_EVAL_EVAL_LABELS_H_
