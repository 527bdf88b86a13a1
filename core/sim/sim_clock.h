#ifndef VLPG_CORE_SIM_SIM_CLOCK_H_
#define VLPG_CORE_SIM_SIM_CLOCK_H_

#include <cstdint>

namespace vlpg {

// Simulated time advancing in fixed steps (docs/architecture.md, "Choices the paper leaves
// open"): as fast as the CPU allows in evaluation; a service paces the steps to a chosen
// real-time rate outside core/. Time is kept as a tick count, so it never drifts however many
// steps are taken.
class SimClock {
 public:
  // Throws std::invalid_argument unless 'period_s' is positive and finite.
  explicit SimClock(double period_s);

  double period_s() const { return period_s_; }
  std::int64_t ticks() const { return ticks_; }
  // Simulated seconds since the start: ticks() * period_s().
  double now_s() const { return static_cast<double>(ticks_) * period_s_; }
  // Advances by one period.
  void advance() { ++ticks_; }

 private:
  double period_s_;
  std::int64_t ticks_ = 0;
};

}  // namespace vlpg

#endif  // VLPG_CORE_SIM_SIM_CLOCK_H_
