#ifndef VLPG_CORE_GEOMETRY_CAMERA_MODEL_H_
#define VLPG_CORE_GEOMETRY_CAMERA_MODEL_H_

#include <optional>

#include "core/geometry/angle.h"

namespace vlpg {

struct CameraOptions {
  double hfov_rad = kPi / 2.0;  // Horizontal field of view, rad, in (0, pi); 90 deg, as every FOV.
  int image_width = 640;        // Image width, pixels, > 0.
  int image_height = 480;       // Image height, pixels, > 0.
  double max_range_m = 4.0;     // Farthest distance at which things are seen, m, > 0.
  double height_m = 0.6;        // Height of the optical centre above the floor, m, >= 0.
  double pitch_rad = 0.0;       // Tilt of the optical axis, rad (positive down), in (-pi/2, pi/2).

  // Throws std::invalid_argument naming the first field that is out of its range.
  void validate() const;
};

// A pinhole camera with square pixels and the principal point at the image centre. Bearings are
// in the camera's horizontal frame, 0 along the optical axis, positive to the left (as ROS yaw).
// Columns are continuous: u = 0 is the left edge of the image, u = image_width the right edge.
class CameraModel {
 public:
  // Throws std::invalid_argument if 'options' does not validate.
  explicit CameraModel(CameraOptions options);

  const CameraOptions& options() const { return options_; }
  // The focal length fx = (image_width / 2) / tan(hfov / 2), pixels.
  double focal_px() const { return focal_px_; }
  // Returns the bearing (rad) of image column 'u' (pixels); u outside [0, width] extrapolates.
  double bearing_of_column(double u) const;
  // Returns the column in [0, image_width] that sees 'bearing' (rad), or nullopt outside the FOV.
  std::optional<double> column_of_bearing(double bearing) const;
  // Returns true if 'bearing' (rad, wrapped first) is within +-hfov/2, edges included (to 1e-12).
  bool in_fov(double bearing) const;
  // The vertical field of view 2 atan((image_height / 2) / fx), rad.
  double vfov_rad() const;

 private:
  CameraOptions options_;
  double focal_px_;
};

}  // namespace vlpg

#endif  // VLPG_CORE_GEOMETRY_CAMERA_MODEL_H_
