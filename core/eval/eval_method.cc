#include "core/eval/eval_method.h"

namespace vlpg {

std::string_view to_string(EvalMethod method) {
  switch (method) {
    case EvalMethod::kFrontier:
      return "frontier";
    case EvalMethod::kVlpg:
      return "vlpg";
    case EvalMethod::kVlpgCentering:
      return "vlpg_centering";
    case EvalMethod::kVlpgNav:
      return "vlpg_nav";
    case EvalMethod::kVlpgNavFallback:
      return "vlpg_nav_fallback";
    case EvalMethod::kVlpgNavSearch:
      return "vlpg_nav_search";
  }
  return "unknown";
}

std::vector<EvalMethod> all_methods() {
  return {EvalMethod::kFrontier, EvalMethod::kVlpg, EvalMethod::kVlpgCentering,
          EvalMethod::kVlpgNav, EvalMethod::kVlpgNavFallback};
}

std::vector<EvalMethod> known_methods() {
  std::vector<EvalMethod> methods = all_methods();
  methods.push_back(EvalMethod::kVlpgNavSearch);
  return methods;
}

std::optional<EvalMethod> parse_method(std::string_view name) {
  for (EvalMethod m : known_methods()) {
    if (to_string(m) == name) return m;
  }
  return std::nullopt;
}

MissionOptions mission_options_for(EvalMethod method, const MissionOptions& base) {
  MissionOptions o = base;
  o.centering = method != EvalMethod::kFrontier && method != EvalMethod::kVlpg;
  const bool ours = method == EvalMethod::kVlpgNavFallback || method == EvalMethod::kVlpgNavSearch;
  o.local_search = method == EvalMethod::kVlpgNav || ours;
  o.next_cluster_fallback = ours;
  o.search_unknown = method == EvalMethod::kVlpgNavSearch;
  return o;
}

}  // namespace vlpg
