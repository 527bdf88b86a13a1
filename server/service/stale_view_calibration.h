#ifndef VLPG_SERVER_SERVICE_STALE_VIEW_CALIBRATION_H_
#define VLPG_SERVER_SERVICE_STALE_VIEW_CALIBRATION_H_

#include <cstdint>
#include <string>

#include "core/graph/stale_views.h"
#include "core/graph/viewpoint_query.h"
#include "core/perception/encoder.h"
#include "core/perception/frame_embedding.h"
#include "core/sim/simulated_robot.h"
#include "core/sim/world.h"

namespace vlpg::server {

// How the stale rule is checked for one encoder on revisits, as a mission revisits a viewpoint:
// a stored view of an object (a camera 'min_range_m'..'max_range_m' from an instance, facing it
// within 'aim_rad', whose view scores p(object) >= the rule's shown_probability), then a fresh
// view within 'radius_m' and 'heading_rad' of it and two more turned 'look_rad' to either side (a
// mission looking around at a viewpoint), all embedded as the service embeds a robot's
// frame (pixels for CLIP, the privileged view and its own noise draw for the simulated
// encoder), the fresh one in the world as it is now. The detector is not asked (the rule's
// worst case). In an unchanged world every stale verdict is a false one.
struct StaleViewCalibrationOptions {
  int pairs = 100;            // Revisit pairs whose stored view shows the object, >= 10.
  double radius_m = 0.15;     // The missions' goal tolerance, m, > 0.
  double heading_rad = 0.15;  // ... and heading tolerance, rad, in (0, pi].
  double min_range_m = 1.0;   // Stored camera from the instance's centre, m, > 0.
  double max_range_m = 3.0;   // m, >= min_range_m.
  double aim_rad = 0.5;       // Heading off the instance's bearing, rad, in [0, pi].
  double look_rad = 0.4;      // The revisit looks this far to either side too, rad, in [0, pi].
  std::uint64_t seed = 1;     // Of the poses (and the simulated encoder's noise draws).
  int max_attempts = 3000;    // Poses tried at most, >= pairs.

  // Throws std::invalid_argument naming the field when a value is out of range.
  void validate() const;
};

struct StaleViewCalibration {
  int pairs = 0;  // Revisits whose stored view showed the object.
  int stale = 0;  // ... that the rule called stale.
};

// The rule 'rule' (with 'query''s logit scale and camera FOV) on revisits of 'object' (an
// instance of 'stored_world'): stored views in 'stored_world', fresh ones in 'fresh_world'
// (the same map; the object maybe moved) by a robot of 'robot' (its camera and radius), 'encoder'
// for the prompts. Throws std::runtime_error when fewer than 10 pairs could be made.
StaleViewCalibration calibrate_stale_views(const World& stored_world, const World& fresh_world,
                                           const std::string& object, const Encoder& encoder,
                                           const FrameEmbedding& embed,
                                           const SimulatedRobotOptions& robot,
                                           const ViewpointQueryOptions& query,
                                           const StaleViewOptions& rule,
                                           const StaleViewCalibrationOptions& options);

}  // namespace vlpg::server

#endif  // VLPG_SERVER_SERVICE_STALE_VIEW_CALIBRATION_H_
