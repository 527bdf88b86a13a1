#ifndef VLPG_CORE_EVAL_GROUND_TRUTH_H_
#define VLPG_CORE_EVAL_GROUND_TRUTH_H_

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/sim/camera_view.h"
#include "core/sim/column_camera.h"
#include "core/sim/sim_detector_options.h"
#include "core/sim/world.h"

namespace vlpg {

struct GroundTruthOptions {
  // An instance counts as seen when it shows in at least this many image columns of the true
  // end view: by default what the simulated detector needs to see it at all, columns, >= 1.
  int min_visible_columns = SimDetectorOptions{}.min_visible_columns;

  // Throws std::invalid_argument naming the first field that is out of its range.
  void validate() const;
};

// How an end pose scores against the world (paper Sec. V-B; docs/architecture.md, "Choices the
// paper leaves open").
struct GroundTruthScore {
  // An instance of the object is inside the FOV, unoccluded and within range: it is among the
  // view's objects with at least min_visible_columns columns.
  bool success = false;
  // |heading - bearing of the line of sight to the instance's centre|, degrees in [0, 180];
  // 180 when the world holds no instance of the object.
  double angular_error_deg = 180.0;
  // The instance the angle is measured to: the nearest seen one, else the nearest one.
  std::optional<std::int32_t> instance;
  int visible_columns = 0;  // Columns in which 'instance' shows, 0 when it is not seen.
};

// The centre of 'object': the area centroid of its footprint, or its pose without a footprint.
Eigen::Vector2d object_center(const WorldObject& object);

// The centres of the instances of 'world' that 'object_phrase' names (category or alias, as the
// simulated detector matches), in object index order, heading 0: EpisodeRecord::objects.
std::vector<Pose2> instance_centers(const World& world, std::string_view object_phrase);

// Scores 'view', rendered at the TRUE end pose in 'world', for 'object_phrase' (an object
// phrase or a CLIP prompt). Throws std::invalid_argument if 'options' does not validate or an
// object index of 'view' is outside 'world'.
GroundTruthScore score_end_view(const World& world, const CameraView& view,
                                std::string_view object_phrase,
                                const GroundTruthOptions& options = {});

// As above, rendering the view of 'camera' (of 'world') at 'end_pose'.
GroundTruthScore score_end_pose(const World& world, const ColumnCamera& camera,
                                const Pose2& end_pose, std::string_view object_phrase,
                                const GroundTruthOptions& options = {});

}  // namespace vlpg

#endif  // VLPG_CORE_EVAL_GROUND_TRUTH_H_
