#include "core/sim/sim_detector.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "core/sim/concept_space_random.h"
#include "core/sim/object_match.h"

namespace vlpg {
namespace {

// The random numbers of one detect_view() call, drawn up front in a fixed order so that a
// (view, phrase, seed) triple always gives the same answer.
struct DetectionDraws {
  double miss = 0.0;            // Uniform [0, 1).
  double false_positive = 0.0;  // Uniform [0, 1).
  double edges[4] = {};         // Standard normals: u_min, v_min, u_max, v_max.
  double score = 0.0;           // Standard normal.
};

DetectionDraws draw(std::string_view phrase, std::uint64_t seed) {
  std::mt19937_64 rng(hash_seed(phrase, seed));
  DetectionDraws d;
  d.miss = draw_uniform(rng);
  d.false_positive = draw_uniform(rng);
  for (double& e : d.edges) e = draw_standard_normal(rng);
  d.score = draw_standard_normal(rng);
  return d;
}

int noisy_edge(int edge, double sigma_px, double normal, int size) {
  const double moved = static_cast<double>(edge) + sigma_px * normal;
  return std::clamp(static_cast<int>(std::lround(moved)), 0, std::max(0, size - 1));
}

}  // namespace

SimDetector::SimDetector(const std::vector<WorldObject>& objects, SimDetectorOptions options)
    : options_((options.validate(), std::move(options))), space_(objects, options_.space) {}

std::optional<Detection> SimDetector::detect(const cv::Mat& /*frame*/,
                                             std::string_view /*object_phrase*/) const {
  throw std::logic_error(
      "SimDetector::detect: the simulated detector works on camera views (detect_view with a "
      "CameraView and its World), not pixels; use a real detector for frames");
}

std::optional<Detection> SimDetector::detect_view(const CameraView& view, const World& world,
                                                  std::string_view object_phrase,
                                                  std::uint64_t seed) const {
  const std::string phrase = object_phrase_of_prompt(object_phrase);
  const VisibleObject* target = nullptr;
  const VisibleObject* confusable = nullptr;
  for (const VisibleObject& seen : view.objects) {
    if (seen.object < 0 || static_cast<std::size_t>(seen.object) >= world.objects.size()) {
      throw std::invalid_argument("SimDetector::detect_view: object index " +
                                  std::to_string(seen.object) + " is outside the world's " +
                                  std::to_string(world.objects.size()) + " objects");
    }
    if (seen.columns < options_.min_visible_columns) continue;
    const WorldObject& object = world.objects[static_cast<std::size_t>(seen.object)];
    const VisibleObject** best = nullptr;
    if (object_named_by(object, phrase)) {
      best = &target;
    } else if (space_.confusable(phrase, object.category)) {
      best = &confusable;
    } else {
      continue;
    }
    if (*best == nullptr || seen.columns > (*best)->columns) *best = &seen;
  }
  const DetectionDraws d = draw(phrase, seed);
  const VisibleObject* found = nullptr;
  double mean_score = options_.true_score;
  if (target != nullptr && d.miss >= options_.miss_probability) {
    found = target;
  } else if (confusable != nullptr && d.false_positive < options_.false_positive_probability) {
    found = confusable;
    mean_score = options_.false_positive_score;
  }
  if (found == nullptr) return std::nullopt;
  const double sigma = options_.box_sigma_px;
  const int u_a = noisy_edge(found->u_min, sigma, d.edges[0], view.image_width);
  const int v_a = noisy_edge(found->v_min, sigma, d.edges[1], view.image_height);
  const int u_b = noisy_edge(found->u_max, sigma, d.edges[2], view.image_width);
  const int v_b = noisy_edge(found->v_max, sigma, d.edges[3], view.image_height);
  const double score = std::clamp(mean_score + options_.score_sigma * d.score, 0.0, 1.0);
  return Detection{
      std::min(u_a, u_b),        std::min(v_a, v_b), std::max(u_a, u_b), std::max(v_a, v_b), score,
      std::string(object_phrase)};
}

}  // namespace vlpg
