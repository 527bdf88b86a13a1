#include "core/geometry/angle.h"

#include <cmath>

namespace vlpg {

double wrap_angle(double angle) {
  double wrapped = std::fmod(angle + kPi, 2.0 * kPi);
  if (wrapped < 0.0) wrapped += 2.0 * kPi;
  wrapped -= kPi;
  // fmod can round up to exactly +pi for inputs just below an odd multiple of pi.
  return wrapped >= kPi ? -kPi : wrapped;
}

double angle_difference(double from, double to) { return wrap_angle(to - from); }

}  // namespace vlpg
