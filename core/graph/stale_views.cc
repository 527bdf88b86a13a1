#include "core/graph/stale_views.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

#include "core/options/option_checks.h"

namespace vlpg {
namespace {

std::vector<float> unit(std::span<const float> v) {
  double norm2 = 0.0;
  for (const float x : v) norm2 += static_cast<double>(x) * x;
  const double inv = 1.0 / std::sqrt(norm2);
  std::vector<float> u(v.size());
  for (std::size_t i = 0; i < u.size(); ++i) u[i] = static_cast<float>(v[i] * inv);
  return u;
}

double dot(std::span<const float> a, std::span<const float> b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += static_cast<double>(a[i]) * b[i];
  return sum;
}

// Eq. 3: the softmax over the two prompts is a sigmoid of the scaled difference of the view's
// cosine similarities 's_object' and 's_other' to them.
double probability(double s_object, double s_other, double logit_scale) {
  return 1.0 / (1.0 + std::exp(-logit_scale * (s_object - s_other)));
}

// Where a view without the object says it is not: the middle of its camera's FOV, near.
FovOptions absent_cone(FovOptions fov, const StaleViewOptions& options) {
  fov.hfov_rad = std::min(fov.hfov_rad, options.absent_hfov_rad);
  fov.max_range_m = std::min(fov.max_range_m, options.absent_range_m);
  return fov;
}

// What a node's camera saw, as far as a view's absence can speak for it.
FovOptions sight(FovOptions fov, const StaleViewOptions& options) {
  fov.max_range_m = std::min(fov.max_range_m, options.absent_range_m);
  return fov;
}

}  // namespace

void StaleViewOptions::validate() const {
  const OptionChecks checks("StaleViewOptions");
  checks.require(shown_probability > 0.0 && shown_probability <= 1.0, "shown_probability",
                 shown_probability, "in (0, 1]");
  checks.require(absent_probability >= 0.0 && absent_probability < shown_probability,
                 "absent_probability", absent_probability, "in [0, shown_probability)");
  checks.require(min_coverage > 0.0 && min_coverage <= 1.0, "min_coverage", min_coverage,
                 "in (0, 1]");
  checks.require(absent_hfov_rad > 0.0 && absent_hfov_rad < std::numbers::pi, "absent_hfov_rad",
                 absent_hfov_rad, "in (0, pi)");
  checks.positive(absent_range_m, "absent_range_m");
}

double object_probability(const PoseGraph& graph, NodeId id, const TextQuery& text,
                          double logit_scale) {
  assert(graph.row_of(id));
  return probability(graph.similarity(id, unit(text.object_prompt)),
                     graph.similarity(id, unit(text.other_prompt)), logit_scale);
}

StaleViews::StaleViews(const OccupancyGrid& map, const FovOptions& fov,
                       const StaleViewOptions& options)
    : options_((options.validate(), options)),
      absent_(map, absent_cone(fov, options_)),
      sight_(map, sight(fov, options_)),
      seen_without_(static_cast<std::size_t>(map.width()) * map.height(), 0) {}

double StaleViews::sight_coverage(const Pose2& camera) {
  sight_.rasterize(camera, scratch_);
  std::size_t covered = 0;
  for (const std::int32_t c : scratch_) covered += seen_without_[static_cast<std::size_t>(c)];
  return scratch_.empty() ? 0.0
                          : static_cast<double>(covered) / static_cast<double>(scratch_.size());
}

std::vector<NodeId> StaleViews::review(const PoseGraph& graph, const NodeInput& fresh,
                                       const MissionView& mission) {
  std::vector<NodeId> stale;
  if (!options_.enabled || mission.object_detected) return stale;
  const std::vector<float> object = unit(mission.text.object_prompt);
  const std::vector<float> other = unit(mission.text.other_prompt);
  const std::vector<float> view = unit(fresh.embedding);
  if (probability(dot(view, object), dot(view, other), mission.logit_scale) >
      options_.absent_probability) {
    return stale;  // The view may show the object: it says nothing is out of date.
  }
  absent_.rasterize(fresh.pose, scratch_);
  for (const std::int32_t c : scratch_) seen_without_[static_cast<std::size_t>(c)] = 1;
  // Only nodes whose camera could share a cell with this view may have become stale.
  const double reach = 2.0 * sight_.options().max_range_m;
  for (const NodeId id : graph.nodes_within(fresh.pose.translation(), reach)) {
    const double p =
        probability(graph.similarity(id, object), graph.similarity(id, other), mission.logit_scale);
    if (p < options_.shown_probability) continue;
    if (sight_coverage(graph.nodes()[*graph.row_of(id)].pose) >= options_.min_coverage) {
      stale.push_back(id);
    }
  }
  std::sort(stale.begin(), stale.end());
  return stale;
}

ViewReview review_view(const PoseGraph& graph, const NodeInput& fresh, StaleViews* stale,
                       const MissionView* mission) {
  assert((stale == nullptr) == (mission == nullptr));
  ViewReview review;
  review.insert = graph.test_novelty(fresh);  // Validates; throws GraphError.
  if (stale != nullptr) review.retired = stale->review(graph, fresh, *mission);
  if (!review.retired.empty() && !review.insert.inserted()) {
    review.insert.decision = InsertDecision::kInsertedNovelView;
  }
  return review;
}

}  // namespace vlpg
