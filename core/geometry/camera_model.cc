#include "core/geometry/camera_model.h"

#include <algorithm>
#include <cmath>

#include "core/options/option_checks.h"

namespace vlpg {
namespace {

// Bearings this close outside the FOV edge count as inside, so that bearing_of_column(0) and
// bearing_of_column(width), which round either way, stay in the FOV.
constexpr double kFovEdgeToleranceRad = 1e-12;

}  // namespace

void CameraOptions::validate() const {
  const OptionChecks checks("CameraOptions");
  checks.require(std::isfinite(hfov_rad) && hfov_rad > 0.0 && hfov_rad < kPi, "hfov_rad", hfov_rad,
                 "in (0, pi)");
  checks.require(image_width > 0, "image_width", image_width, "> 0");
  checks.require(image_height > 0, "image_height", image_height, "> 0");
  checks.positive(max_range_m, "max_range_m");
  checks.non_negative(height_m, "height_m");
  checks.require(std::isfinite(pitch_rad) && std::abs(pitch_rad) < kPi / 2.0, "pitch_rad",
                 pitch_rad, "in (-pi/2, pi/2)");
}

CameraModel::CameraModel(CameraOptions options) : options_(options) {
  options_.validate();
  focal_px_ = 0.5 * options_.image_width / std::tan(0.5 * options_.hfov_rad);
}

double CameraModel::bearing_of_column(double u) const {
  return std::atan((0.5 * options_.image_width - u) / focal_px_);
}

std::optional<double> CameraModel::column_of_bearing(double bearing) const {
  if (!in_fov(bearing)) return std::nullopt;
  const double u = 0.5 * options_.image_width - focal_px_ * std::tan(wrap_angle(bearing));
  // Clamp the rounding at the FOV edges so that the documented [0, width] range holds.
  return std::clamp(u, 0.0, static_cast<double>(options_.image_width));
}

bool CameraModel::in_fov(double bearing) const {
  return std::abs(wrap_angle(bearing)) <= 0.5 * options_.hfov_rad + kFovEdgeToleranceRad;
}

double CameraModel::vfov_rad() const {
  return 2.0 * std::atan(0.5 * options_.image_height / focal_px_);
}

}  // namespace vlpg
