#ifndef VLPG_CORE_EVAL_OBJECT_FINDABILITY_H_
#define VLPG_CORE_EVAL_OBJECT_FINDABILITY_H_

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/sim/column_camera.h"
#include "core/sim/sim_detector_options.h"
#include "core/sim/world.h"

namespace vlpg {

// Where findability looks for a view of an object: poses on rings around its centre, facing it.
struct FindabilityOptions {
  double min_range_m = 0.5;    // Innermost ring, metres, > 0.
  double range_step_m = 0.25;  // Between rings, out to the camera's range, metres, > 0.
  int bearings = 16;           // Poses per ring, >= 1.
  // Seen means in at least this many columns: what the detector and the ground truth need.
  int min_visible_columns = SimDetectorOptions{}.min_visible_columns;

  // Throws std::invalid_argument naming the first field out of range.
  void validate() const;
};

// A pose whose cell is set in 'reachable' (reachable_cells(), by linear index of world.map)
// from which 'camera' sees world.objects['index'] in options.min_visible_columns columns or
// more, facing the object's centre; nullopt when no ring pose does. Rings are tried from 1 m
// outwards, then the nearer ones.
std::optional<Pose2> viewing_pose(const World& world, const ColumnCamera& camera, std::size_t index,
                                  const std::vector<std::uint8_t>& reachable,
                                  const FindabilityOptions& options = {});

// Why 'object_phrase' cannot be found in 'world' (no instance, or none has a viewing_pose()),
// or nullopt when one instance can be seen.
std::optional<std::string> unfindable_reason(const World& world, const ColumnCamera& camera,
                                             std::string_view object_phrase,
                                             const std::vector<std::uint8_t>& reachable,
                                             const FindabilityOptions& options = {});

}  // namespace vlpg

#endif  // VLPG_CORE_EVAL_OBJECT_FINDABILITY_H_
