#ifndef VLPG_CORE_PERCEPTION_CLIP_FRAME_DETECTOR_H_
#define VLPG_CORE_PERCEPTION_CLIP_FRAME_DETECTOR_H_

#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/perception/clip/clip_detector.h"
#include "core/perception/detector.h"

namespace vlpg {

// ClipDetector as a mission runs it: one phrase is detected in frame after frame, so its prompt
// goes through the text tower once, not once per frame. Boxes are ClipDetector's exactly
// (same similarity map, same thresholds). Thread-safe; the cache only grows.
class ClipFrameDetector final : public Detector {
 public:
  // Throws std::invalid_argument on bad 'options' or a null 'encoder'.
  ClipFrameDetector(std::shared_ptr<const ClipEncoder> encoder, ClipDetectorOptions options);

  std::optional<Detection> detect(const cv::Mat& frame,
                                  std::string_view object_phrase) const override;

  const ClipDetectorOptions& options() const { return options_; }

 private:
  // The unit text embedding of the detector's prompt for 'object_phrase', computed once.
  std::vector<float> phrase_embedding(std::string_view object_phrase) const;

  std::shared_ptr<const ClipEncoder> encoder_;
  ClipDetectorOptions options_;
  ClipDetector detector_;
  mutable std::mutex mutex_;
  mutable std::map<std::string, std::vector<float>, std::less<>> phrases_;
};

}  // namespace vlpg

#endif  // VLPG_CORE_PERCEPTION_CLIP_FRAME_DETECTOR_H_
