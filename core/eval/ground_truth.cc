#include "core/eval/ground_truth.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/geometry/angle.h"
#include "core/options/option_checks.h"
#include "core/sim/concept_space.h"
#include "core/sim/object_match.h"

namespace vlpg {
namespace {

// Angle between the heading of 'pose' and the line of sight from it to 'target', degrees.
double angular_error_deg(const Pose2& pose, const Eigen::Vector2d& target) {
  const Eigen::Vector2d d = target - pose.translation();
  if (d.squaredNorm() == 0.0) return 0.0;
  const double bearing = std::atan2(d.y(), d.x());
  return std::abs(rad_to_deg(angle_difference(pose.theta, bearing)));
}

// Columns in which object 'index' shows in 'view', 0 when it does not.
int visible_columns(const CameraView& view, std::int32_t index) {
  for (const VisibleObject& seen : view.objects) {
    if (seen.object == index) return seen.columns;
  }
  return 0;
}

void check_view_indices(const World& world, const CameraView& view) {
  for (const VisibleObject& seen : view.objects) {
    if (seen.object < 0 || static_cast<std::size_t>(seen.object) >= world.objects.size()) {
      throw std::invalid_argument("score_end_view: object index " + std::to_string(seen.object) +
                                  " is outside the world's " +
                                  std::to_string(world.objects.size()) + " objects");
    }
  }
}

}  // namespace

void GroundTruthOptions::validate() const {
  const OptionChecks checks("GroundTruthOptions");
  checks.require(min_visible_columns >= 1, "min_visible_columns", min_visible_columns, ">= 1");
}

Eigen::Vector2d object_center(const WorldObject& object) {
  const std::vector<Eigen::Vector2d>& p = object.footprint;
  if (p.empty()) return object.pose.translation();
  double twice_area = 0.0;
  Eigen::Vector2d weighted = Eigen::Vector2d::Zero();
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
    const double cross = p[j].x() * p[i].y() - p[i].x() * p[j].y();
    twice_area += cross;
    weighted += cross * (p[j] + p[i]);
    mean += p[i];
  }
  mean /= static_cast<double>(p.size());
  // A degenerate (zero-area) footprint has no centroid; its corners' mean stands in.
  if (std::abs(twice_area) < 1e-12) return mean;
  return weighted / (3.0 * twice_area);
}

std::vector<Pose2> instance_centers(const World& world, std::string_view object_phrase) {
  std::vector<Pose2> centers;
  const std::string phrase = object_phrase_of_prompt(object_phrase);
  for (const std::int32_t i : objects_named_by(world.objects, phrase)) {
    const Eigen::Vector2d c = object_center(world.objects[static_cast<std::size_t>(i)]);
    centers.push_back({c.x(), c.y(), 0.0});
  }
  return centers;
}

GroundTruthScore score_end_view(const World& world, const CameraView& view,
                                std::string_view object_phrase, const GroundTruthOptions& options) {
  options.validate();
  check_view_indices(world, view);
  const std::string phrase = object_phrase_of_prompt(object_phrase);
  GroundTruthScore score;
  double best_seen = std::numeric_limits<double>::infinity();
  double best_any = std::numeric_limits<double>::infinity();
  std::optional<std::int32_t> nearest_any;
  for (const std::int32_t i : objects_named_by(world.objects, phrase)) {
    const double range =
        (object_center(world.objects[static_cast<std::size_t>(i)]) - view.pose.translation())
            .norm();
    const int columns = visible_columns(view, i);
    if (columns >= options.min_visible_columns && range < best_seen) {
      best_seen = range;
      score.success = true;
      score.instance = i;
    }
    if (range < best_any) {
      best_any = range;
      nearest_any = i;
    }
  }
  if (!score.success) score.instance = nearest_any;
  if (score.instance) {
    const WorldObject& target = world.objects[static_cast<std::size_t>(*score.instance)];
    score.angular_error_deg = angular_error_deg(view.pose, object_center(target));
    score.visible_columns = visible_columns(view, *score.instance);
  }
  return score;
}

GroundTruthScore score_end_pose(const World& world, const ColumnCamera& camera,
                                const Pose2& end_pose, std::string_view object_phrase,
                                const GroundTruthOptions& options) {
  return score_end_view(world, camera.render_view(end_pose), object_phrase, options);
}

}  // namespace vlpg
