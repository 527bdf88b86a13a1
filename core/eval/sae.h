#ifndef VLPG_CORE_EVAL_SAE_H_
#define VLPG_CORE_EVAL_SAE_H_

#include <vector>

#include "core/eval/episode_record.h"

namespace vlpg {

// dtheta_max of the success-weighted angular error, degrees: the camera's horizontal FOV (paper
// eq. 8 and Sec. V-B).
inline constexpr double kSaeMaxAngularErrorDeg = 90.0;

// The summand of paper eq. 8: S * exp(-(dtheta / dtheta_max)^2), 0 when not 'success'. Throws
// std::invalid_argument if 'angular_error_deg' is negative or not finite on a success, or
// 'dtheta_max_deg' is not positive and finite.
double sae_term(bool success, double angular_error_deg,
                double dtheta_max_deg = kSaeMaxAngularErrorDeg);

// SAE (paper eq. 8) over 'records': the mean of sae_term(success, angular_error_deg), recomputed
// from those fields rather than read from EpisodeRecord::sae_term. Throws std::invalid_argument
// when 'records' is empty.
double sae(const std::vector<EpisodeRecord>& records,
           double dtheta_max_deg = kSaeMaxAngularErrorDeg);

}  // namespace vlpg

#endif  // VLPG_CORE_EVAL_SAE_H_
