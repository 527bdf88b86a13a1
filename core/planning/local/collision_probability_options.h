#ifndef VLPG_CORE_PLANNING_LOCAL_COLLISION_PROBABILITY_OPTIONS_H_
#define VLPG_CORE_PLANNING_LOCAL_COLLISION_PROBABILITY_OPTIONS_H_

namespace vlpg {

// The pose uncertainty behind p_s_i, the probability that a trajectory is still collision-free
// at segment i (paper Sec. II-D; MPEPC, Park et al. IROS 2012).
struct CollisionProbabilityOptions {
  double pose_sigma_m =
      0.05;  // Standard deviation of the position error towards the nearest obstacle, m.

  // Throws std::invalid_argument naming the field when pose_sigma_m is not positive and finite.
  void validate() const;
};

}  // namespace vlpg

#endif  // VLPG_CORE_PLANNING_LOCAL_COLLISION_PROBABILITY_OPTIONS_H_
