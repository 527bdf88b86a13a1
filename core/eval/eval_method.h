#ifndef VLPG_CORE_EVAL_EVAL_METHOD_H_
#define VLPG_CORE_EVAL_EVAL_METHOD_H_

#include <optional>
#include <string_view>
#include <vector>

#include "core/nav/mission_options.h"

namespace vlpg {

// The methods compared (paper Sec. V-C), plus ours.
enum class EvalMethod {
  kFrontier,         // Baseline 1: frontier exploration with the detector, no prior graph.
  kVlpg,             // Baseline 2: the VLPG initial viewpoint only.
  kVlpgCentering,    // Baseline 3: VLPG + object centering.
  kVlpgNav,          // VLPG-Nav as in the paper: + local search.
  kVlpgNavFallback,  // Ours: VLPG-Nav + the next-ranked cluster when local search fails.
  // Ours, not the paper's: the fallback method + a search where the graph has no views when
  // the graph does not know the object (MissionOptions::search_unknown).
  kVlpgNavSearch,
};

std::string_view to_string(EvalMethod method);
// Parses a name of to_string(); nullopt for anything else.
std::optional<EvalMethod> parse_method(std::string_view name);
// The paper's methods and the fallback, in the paper's order: `vlpg-nav eval`'s "all", whose
// tables are the paper's. The search is asked for by name: on the paper's scenarios the graph
// knows every object, so it would only add a row equal to the fallback's.
std::vector<EvalMethod> all_methods();
// all_methods() and the extensions after them.
std::vector<EvalMethod> known_methods();
// 'base' with the parts of the method switched on or off.
MissionOptions mission_options_for(EvalMethod method, const MissionOptions& base);

}  // namespace vlpg

#endif  // VLPG_CORE_EVAL_EVAL_METHOD_H_
