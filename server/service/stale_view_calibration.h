#ifndef VLPG_SERVER_SERVICE_STALE_VIEW_CALIBRATION_H_
#define VLPG_SERVER_SERVICE_STALE_VIEW_CALIBRATION_H_

#include <cstdint>

#include "core/graph/stale_views.h"
#include "core/perception/frame_embedding.h"
#include "core/sim/simulated_robot.h"
#include "core/sim/world.h"

namespace vlpg::server {

// How the stale rule's cosine threshold is found for one encoder: same-place view pairs of an
// unchanged scene (the second camera within the rule's radius and heading of the first, at
// random free poses of the world), each view embedded as the service embeds a robot's frame
// (pixels for CLIP, the privileged view and its own noise draw for the simulated encoder).
// The threshold is their 'quantile' similarity less 'margin': so an unchanged house retires
// about 'quantile' of the revisits' matches, and only a change that costs more than the
// encoder's own same-place spread (its noise, the view's small shifts) retires a view.
struct StaleViewCalibrationOptions {
  int pairs = 150;           // View pairs sampled, >= 10.
  double quantile = 0.01;    // Of their similarities, in (0, 0.5).
  double margin = 0.02;      // Below that quantile, cosine, >= 0.
  std::uint64_t seed = 1;    // Of the poses (and the simulated encoder's noise draws).
  int max_attempts = 20000;  // Poses tried at most (most random poses are in walls), >= pairs.

  // Throws std::invalid_argument naming the field when a value is out of range.
  void validate() const;
};

struct StaleViewCalibration {
  int pairs = 0;                     // Pairs embedded (both views embedded).
  double min_similarity = 1.0;       // The lowest pair's.
  double quantile_similarity = 1.0;  // options.quantile's.
  double stale_similarity = 0.0;     // The threshold: quantile_similarity - margin.
};

// Measures 'embed' on view pairs of 'world' seen by a robot of 'robot' (its camera and radius)
// for the same-place radius and heading of 'rule'. Throws std::runtime_error when fewer than
// 10 pairs could be embedded (a world without free space, an encoding that reads nothing).
StaleViewCalibration calibrate_stale_similarity(const World& world, const FrameEmbedding& embed,
                                                const SimulatedRobotOptions& robot,
                                                const StaleViewOptions& rule,
                                                const StaleViewCalibrationOptions& options);

}  // namespace vlpg::server

#endif  // VLPG_SERVER_SERVICE_STALE_VIEW_CALIBRATION_H_
