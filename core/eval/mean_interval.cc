#include "core/eval/mean_interval.h"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace vlpg {
namespace {

// t_{0.975, dof} for dof = 1..30 (index dof - 1).
constexpr std::array<double, 30> kT975 = {
    12.7062, 4.3027, 3.1824, 2.7764, 2.5706, 2.4469, 2.3646, 2.3060, 2.2622, 2.2281,
    2.2010,  2.1788, 2.1604, 2.1448, 2.1314, 2.1199, 2.1098, 2.1009, 2.0930, 2.0860,
    2.0796,  2.0739, 2.0687, 2.0639, 2.0595, 2.0555, 2.0518, 2.0484, 2.0452, 2.0423};

// Beyond dof 30 the quantile is close to linear in 1/dof; the last point is dof = infinity.
struct TailPoint {
  double inverse_dof;
  double t;
};
constexpr std::array<TailPoint, 4> kTail = {
    {{1.0 / 40.0, 2.0211}, {1.0 / 60.0, 2.0003}, {1.0 / 120.0, 1.9799}, {0.0, 1.95996}}};

}  // namespace

double student_t_975(int dof) {
  if (dof < 1) {
    throw std::invalid_argument("student_t_975: dof must be >= 1, got " + std::to_string(dof));
  }
  if (dof <= 30) return kT975[static_cast<std::size_t>(dof - 1)];
  const double x = 1.0 / dof;
  TailPoint previous{1.0 / 30.0, kT975.back()};
  for (const TailPoint& p : kTail) {
    if (x >= p.inverse_dof) {
      const double f = (x - p.inverse_dof) / (previous.inverse_dof - p.inverse_dof);
      return p.t + f * (previous.t - p.t);
    }
    previous = p;
  }
  return kTail.back().t;
}

MeanInterval mean_interval(const std::vector<double>& samples) {
  if (samples.empty()) throw std::invalid_argument("mean_interval: no samples");
  const double n = static_cast<double>(samples.size());
  double sum = 0.0;
  for (const double v : samples) sum += v;
  MeanInterval result;
  result.mean = sum / n;
  result.samples = static_cast<int>(samples.size());
  if (samples.size() < 2) return result;
  double squares = 0.0;
  for (const double v : samples) squares += (v - result.mean) * (v - result.mean);
  const double sd = std::sqrt(squares / (n - 1.0));
  result.half_width = student_t_975(result.samples - 1) * sd / std::sqrt(n);
  return result;
}

}  // namespace vlpg
