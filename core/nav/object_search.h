#ifndef VLPG_CORE_NAV_OBJECT_SEARCH_H_
#define VLPG_CORE_NAV_OBJECT_SEARCH_H_

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "core/geometry/camera_model.h"
#include "core/geometry/pose2.h"
#include "core/nav/exploration_controller.h"
#include "core/nav/object_search_options.h"
#include "core/nav/robot.h"
#include "core/perception/camera_frame.h"
#include "core/perception/detection.h"

namespace vlpg {

// A mission's search for an object its VLPG does not know ("find my teddy bear" where the
// exploration that built the graph missed a room): an ExplorationController over the mission's
// robot whose camera coverage starts marked seen from the graph's views, so it drives first to
// the frontiers of the robot's map, then to the free cells no view of the graph saw, nearest
// first; in rounds while a round sees more (ObjectSearchOptions::min_round_gain). It does not
// detect: the mission watches Robot::observe every cycle and, on a confirmed box, drives to
// approach(), resuming the search with tick() when the object is lost.
class ObjectSearch {
 public:
  // Keeps a reference to 'robot'. 'graph_views' are the camera poses of the VLPG's nodes (the
  // robot's map frame); the search ends after 'time_left_s' of robot time, > 0. Throws
  // std::invalid_argument for bad 'options' or 'time_left_s'.
  ObjectSearch(Robot& robot, std::span<const Pose2> graph_views, double time_left_s,
               const ObjectSearchOptions& options);
  ObjectSearch(const ObjectSearch&) = delete;  // Its rounds' callbacks point back at it.
  ObjectSearch& operator=(const ObjectSearch&) = delete;

  // One control cycle: marks the camera's view seen, picks or follows a goal, commands the
  // robot. Returns false once nothing is left to search or the time ran out (result()).
  bool tick();
  // Where to drive to look at 'detection', boxed in the frame taken at 'camera_pose'.
  Pose2 approach(const Pose2& camera_pose, const Detection& detection,
                 const CameraModel& camera) const;

  std::size_t graph_views() const { return graph_views_; }
  int rounds() const { return rounds_; }
  // The goal driven to (a frontier's or an unseen patch's viewpoint) and its path.
  const std::optional<Pose2>& goal() const { return explorer_->goal(); }
  const std::vector<Pose2>& path() const { return explorer_->path(); }
  // Of the free cells connected to the robot, the fraction the graph's views and the search saw.
  double seen_fraction() const { return explorer_->progress().seen_fraction; }
  // The last round's; complete once tick() returned false, its reason says why it ended.
  const ExplorationResult& result() const { return explorer_->result(); }

 private:
  void start_round();
  bool keep_view(const CameraFrame& frame);

  Robot& robot_;
  ObjectSearchOptions options_;
  double end_s_ = 0.0;
  std::size_t graph_views_ = 0;
  std::vector<Pose2> views_;  // The graph's, then the search's own.
  std::optional<ExplorationController> explorer_;
  double round_start_seen_ = 0.0;
  int rounds_ = 0;
};

}  // namespace vlpg

#endif  // VLPG_CORE_NAV_OBJECT_SEARCH_H_
