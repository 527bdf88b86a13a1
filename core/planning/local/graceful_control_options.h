#ifndef VLPG_CORE_PLANNING_LOCAL_GRACEFUL_CONTROL_OPTIONS_H_
#define VLPG_CORE_PLANNING_LOCAL_GRACEFUL_CONTROL_OPTIONS_H_

namespace vlpg {

// Gains of the pose-following control law of Park & Kuipers (ICRA 2011, "graceful motion").
struct GracefulControlOptions {
  double k1 = 1.0;  // Weight of the target orientation in the reference heading, 1.
  double k2 = 3.0;  // Gain of the fast heading subsystem, 1.
  double beta =
      0.4;  // Speed reduction with curvature in v = v_max / (1 + beta |kappa|^lambda), m^lambda.
  double lambda = 2.0;  // Exponent of the curvature in the same law, 1.
  double approach_gain_per_s =
      1.0;  // Caps v at this gain times the distance left to the target, 1/s.
  double arrival_radius_m = 0.01;  // Within this distance of the target the law commands a stop, m.

  // Throws std::invalid_argument naming the first field that is not positive and finite.
  void validate() const;
};

}  // namespace vlpg

#endif  // VLPG_CORE_PLANNING_LOCAL_GRACEFUL_CONTROL_OPTIONS_H_
