#ifndef VLPG_CORE_SIM_SIM_DETECTOR_H_
#define VLPG_CORE_SIM_SIM_DETECTOR_H_

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "core/perception/detector.h"
#include "core/sim/camera_view.h"
#include "core/sim/concept_space.h"
#include "core/sim/sim_detector_options.h"
#include "core/sim/world.h"

namespace vlpg {

// The simulator's stand-in for an open-vocabulary detector (docs/architecture.md, "Choices the
// paper leaves open"). It knows what the camera sees rather than its pixels, so it detects in a
// CameraView (detect_view); detect() on a frame throws. The box of an object named by the phrase
// (its category or an alias) is its visible pixel extent, so a partly occluded or cut-off object
// gets a partial box, with Gaussian noise on every edge. An object seen in fewer than
// min_visible_columns columns is missed, a visible one with miss_probability. When the queried
// object is not detected, a visible object of a confusable category is reported with
// false_positive_probability and a lower score; as a detector returns its best box only, a
// false positive never hides a true detection.
class SimDetector final : public Detector {
 public:
  // 'objects' (a world's) give the known categories and aliases.
  SimDetector(const std::vector<WorldObject>& objects, SimDetectorOptions options);

  // Throws std::logic_error: the simulated detector works on camera views, not pixels.
  std::optional<Detection> detect(const cv::Mat& frame,
                                  std::string_view object_phrase) const override;

  // The best box of 'object_phrase' (e.g. "stove") in 'view' of 'world', labelled with the
  // phrase; 'seed' seeds every random choice. Throws std::invalid_argument when an object index
  // of 'view' is outside 'world'.
  std::optional<Detection> detect_view(const CameraView& view, const World& world,
                                       std::string_view object_phrase, std::uint64_t seed) const;

 private:
  SimDetectorOptions options_;
  ConceptSpace space_;
};

}  // namespace vlpg

#endif  // VLPG_CORE_SIM_SIM_DETECTOR_H_
