#ifndef VLPG_CORE_PLANNING_LOCAL_COLLISION_PROBABILITY_H_
#define VLPG_CORE_PLANNING_LOCAL_COLLISION_PROBABILITY_H_

#include <vector>

#include "core/map/distance_field.h"
#include "core/planning/local/collision_probability_options.h"
#include "core/planning/trajectory.h"

namespace vlpg {

// Probability that a robot whose footprint clears the nearest obstacle by 'clearance_m' (negative
// when it overlaps) collides, given a Gaussian position error of standard deviation 'sigma_m'
// along the direction to that obstacle: P(e > clearance) = erfc(clearance / (sigma sqrt 2)) / 2.
double collision_probability(double clearance_m, double sigma_m);

// Writes into 'survival' (resized to 'segments') p_s_i for i = 0..segments-1: the product of
// (1 - p_collision) over the samples after the first one up to the end of segment i, with the
// clearance of a sample taken as field.interpolate(position) - 'radius_m'. Non-increasing in i.
void segment_survival(const Trajectory& trajectory, const DistanceField& field, double radius_m,
                      const CollisionProbabilityOptions& options, int segments,
                      std::vector<double>* survival);

}  // namespace vlpg

#endif  // VLPG_CORE_PLANNING_LOCAL_COLLISION_PROBABILITY_H_
