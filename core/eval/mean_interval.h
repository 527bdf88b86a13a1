#ifndef VLPG_CORE_EVAL_MEAN_INTERVAL_H_
#define VLPG_CORE_EVAL_MEAN_INTERVAL_H_

#include <optional>
#include <vector>

namespace vlpg {

// A sample mean with its two-sided 95% Student-t confidence interval, mean +- half_width.
struct MeanInterval {
  double mean = 0.0;
  std::optional<double> half_width;  // Unset for fewer than two samples.
  int samples = 0;                   // n, e.g. the number of seeds.

  double lower() const { return mean - half_width.value_or(0.0); }
  double upper() const { return mean + half_width.value_or(0.0); }
};

// The 0.975 quantile of Student's t with 'dof' >= 1 degrees of freedom: tabulated to 4 decimals
// up to 30, then interpolated linearly in 1/dof through 40, 60, 120 and the normal's 1.95996.
// Throws std::invalid_argument if 'dof' < 1.
double student_t_975(int dof);

// The mean of 'samples' and, for n >= 2, the half-width t_{0.975, n-1} * s / sqrt(n) with s the
// sample standard deviation. Throws std::invalid_argument if 'samples' is empty.
MeanInterval mean_interval(const std::vector<double>& samples);

}  // namespace vlpg

#endif  // VLPG_CORE_EVAL_MEAN_INTERVAL_H_
