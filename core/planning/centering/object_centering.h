#ifndef VLPG_CORE_PLANNING_CENTERING_OBJECT_CENTERING_H_
#define VLPG_CORE_PLANNING_CENTERING_OBJECT_CENTERING_H_

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include "core/geometry/camera_model.h"
#include "core/geometry/pose2.h"
#include "core/planning/local/progress_term.h"
#include "core/planning/trajectory.h"

namespace vlpg {

struct ObjectCenteringOptions {
  // The paper gives no weights; these were tuned with the real MPEPC planner in
  // tests/core/planning/centering/centering_integration_test.cc (with 1 and 1 the progress term's
  // heading cost wins near the viewpoint and the object stays ~40 px off centre).
  double w_orient = 12.0;  // Weight of J_orient (paper eq. 5), per unit of squared c_x, >= 0.
  double w_zoom = 16.0;    // Weight of J_zoom (paper eq. 6), 1/m, >= 0.
  // d_thresh of eq. 7, m, >= 0: the zoom reward ends this close to the object. The paper gives
  // no value; 1 m keeps a household object whole in a 90 deg view.
  double d_thresh_m = 1.0;
  double d_max_m = CameraOptions{}.max_range_m;  // d_max of eq. 7, m, > 0: the camera range.

  // Throws std::invalid_argument naming the first field that is out of its range.
  void validate() const;
};

// The prediction for one trajectory sample.
struct ObjectCenteringSample {
  bool tracked = false;      // The feature is still in front of the camera (see image_jacobian).
  double c_x = 0.0;          // Normalized horizontal error in [-1, 1], right positive.
  double d_obs_m = 0.0;      // Predicted distance to the object point, m (0 if not tracked).
  double cos_theta_c = 0.0;  // Cosine of heading vs line of sight (0 if not tracked).
  double zoom_m = 0.0;       // J_zoom (eq. 6) of the step from this sample to the next, m.
};

// The object-centering progress term of paper Sec. IV-A. From the last detection (bounding-box
// centre column and the occupancy-map range along its line of sight) it fixes an object point,
// predicts its image position over the horizon with the point-feature image Jacobian under the
// trajectory's (v, w), and costs the segment from sample 'begin' to sample 'end' as
//   w_orient * (c_x(end)^2 - c_x(begin)^2) - w_zoom * sum_{k in [begin, end)} J_zoom(k),
//   J_zoom(k) = v_k max(cos theta_c, 0) h_k rho,  rho = max(d_obs - d_thresh, 0) / d_max,
// where d_obs is the predicted distance from the camera to the object point (eqs. 5-7). The zoom
// reward enters with a negative sign. Without an observation every segment costs 0.
// Caches the predictions of the last trajectory seen (segment_cost is called per segment):
// not thread-safe, use one instance per thread.
class ObjectCenteringTerm : public ProgressTerm {
 public:
  // Throws std::invalid_argument if 'options' does not validate.
  ObjectCenteringTerm(ObjectCenteringOptions options, CameraModel camera);

  const ObjectCenteringOptions& options() const { return options_; }
  // Sets the detection: the box centre at column 'bbox_u_px' (pixels, in [0, width]) seen from
  // 'camera_pose' (world frame), its object at 'range_m' (m, > 0) along the line of sight.
  // Throws std::invalid_argument naming the offending value.
  void set_observation(const Pose2& camera_pose, double bbox_u_px, double range_m);
  // Forgets the detection (the object is not in view); the term then costs 0.
  void clear_observation();
  bool has_observation() const { return object_point_.has_value(); }

  std::string_view name() const override { return "object_centering"; }
  // Throws std::out_of_range unless begin < end < trajectory.size().
  double segment_cost(const Trajectory& trajectory, std::size_t begin,
                      std::size_t end) const override;
  // The per-sample predictions for 'trajectory' (empty without an observation); valid until
  // the next call on this term.
  const std::vector<ObjectCenteringSample>& predict(const Trajectory& trajectory) const;

 private:
  ObjectCenteringOptions options_;
  CameraModel camera_;
  std::optional<Eigen::Vector2d> object_point_;  // World frame.
  mutable Trajectory cached_trajectory_;
  mutable std::vector<ObjectCenteringSample> cached_samples_;
  mutable bool cache_valid_ = false;
};

}  // namespace vlpg

#endif  // VLPG_CORE_PLANNING_CENTERING_OBJECT_CENTERING_H_
