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
  }
  return "unknown";
}

std::vector<EvalMethod> all_methods() {
  return {EvalMethod::kFrontier, EvalMethod::kVlpg, EvalMethod::kVlpgCentering,
          EvalMethod::kVlpgNav, EvalMethod::kVlpgNavFallback};
}

std::optional<EvalMethod> parse_method(std::string_view name) {
  for (EvalMethod m : all_methods()) {
    if (to_string(m) == name) return m;
  }
  return std::nullopt;
}

MissionOptions mission_options_for(EvalMethod method, const MissionOptions& base) {
  MissionOptions o = base;
  o.centering = method != EvalMethod::kFrontier && method != EvalMethod::kVlpg;
  o.local_search = method == EvalMethod::kVlpgNav || method == EvalMethod::kVlpgNavFallback;
  o.next_cluster_fallback = method == EvalMethod::kVlpgNavFallback;
  return o;
}

}  // namespace vlpg
