#ifndef VLPG_CORE_PERCEPTION_DETECTOR_H_
#define VLPG_CORE_PERCEPTION_DETECTOR_H_

#include <opencv2/core.hpp>
#include <optional>
#include <string_view>

#include "core/perception/detection.h"

namespace vlpg {

// An open-vocabulary object detector (docs/architecture.md, "The interfaces"):
// a frame and an object phrase give the best box for that phrase, or nothing. Implementations are
// immutable after construction and safe to call concurrently.
class Detector {
 public:
  Detector() = default;
  virtual ~Detector() = default;
  Detector(const Detector&) = delete;
  Detector& operator=(const Detector&) = delete;

  // The highest-scoring box of 'object_phrase' (e.g. "stove") in 'frame' (8-bit BGR), or
  // std::nullopt when the detector finds none.
  virtual std::optional<Detection> detect(const cv::Mat& frame,
                                          std::string_view object_phrase) const = 0;
};

}  // namespace vlpg

#endif  // VLPG_CORE_PERCEPTION_DETECTOR_H_
