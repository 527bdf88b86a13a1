#include "core/planning/local/local_planner_error.h"

namespace vlpg {

StateNotFinite::StateNotFinite(const UnicycleState& state)
    : LocalPlannerError("local planner: state not finite: x " + std::to_string(state.pose.x) +
                        " y " + std::to_string(state.pose.y) + " theta " +
                        std::to_string(state.pose.theta) + " v " + std::to_string(state.v_mps) +
                        " w " + std::to_string(state.w_radps)),
      state_(state) {}

}  // namespace vlpg
