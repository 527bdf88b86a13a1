#include "core/perception/clip_frame_detector.h"

#include <utility>

namespace vlpg {

ClipFrameDetector::ClipFrameDetector(std::shared_ptr<const ClipEncoder> encoder,
                                     ClipDetectorOptions options)
    : encoder_(encoder), options_(options), detector_(std::move(encoder), std::move(options)) {}

std::vector<float> ClipFrameDetector::phrase_embedding(std::string_view object_phrase) const {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto it = phrases_.find(object_phrase);
    if (it != phrases_.end()) return it->second;
  }
  std::string text = options_.prompt;
  text.replace(text.find("{}"), 2, object_phrase);
  std::vector<float> embedding = encoder_->encode_text(text);  // Outside the lock: it is slow.
  const std::lock_guard<std::mutex> lock(mutex_);
  return phrases_.try_emplace(std::string(object_phrase), std::move(embedding)).first->second;
}

std::optional<Detection> ClipFrameDetector::detect(const cv::Mat& frame,
                                                   std::string_view object_phrase) const {
  std::optional<Detection> detection = similarity_to_box(
      detector_.similarity_map(frame, phrase_embedding(object_phrase)), frame.size(), options_);
  if (detection) detection->label = std::string(object_phrase);
  return detection;
}

}  // namespace vlpg
