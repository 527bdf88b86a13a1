#ifndef VLPG_CORE_PLANNING_LOCAL_LOCAL_PLANNER_ERROR_H_
#define VLPG_CORE_PLANNING_LOCAL_LOCAL_PLANNER_ERROR_H_

#include <stdexcept>
#include <string>

#include "core/planning/unicycle_state.h"

namespace vlpg {

// Base of the failures of the local planner.
class LocalPlannerError : public std::runtime_error {
 public:
  explicit LocalPlannerError(const std::string& message) : std::runtime_error(message) {}
};

// The robot state handed to the planner holds a NaN or an infinity.
class StateNotFinite : public LocalPlannerError {
 public:
  explicit StateNotFinite(const UnicycleState& state);
  const UnicycleState& state() const { return state_; }

 private:
  UnicycleState state_;
};

}  // namespace vlpg

#endif  // VLPG_CORE_PLANNING_LOCAL_LOCAL_PLANNER_ERROR_H_
