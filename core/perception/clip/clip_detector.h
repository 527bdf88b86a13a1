#ifndef VLPG_CORE_PERCEPTION_CLIP_CLIP_DETECTOR_H_
#define VLPG_CORE_PERCEPTION_CLIP_CLIP_DETECTOR_H_

#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "core/perception/clip/clip_encoder.h"
#include "core/perception/detector.h"

namespace vlpg {

struct ClipDetectorOptions {
  // Text given to CLIP for a phrase; "{}" is replaced by the object phrase.
  std::string prompt = "a photo of a {}.";
  // Mask level as a fraction of the map's range: cells with similarity >= min + fraction *
  // (max - min) count as the object. In (0, 1).
  double relative_threshold = 0.5;
  // No detection when the best cell's cosine similarity to the text is below this. In [-1, 1];
  // the default -1 always returns the best region.
  double min_peak_similarity = -1.0;
  // A box's score is sigmoid(score_slope * (peak - score_midpoint)) of its peak cell's cosine
  // similarity: the dense objective the shipped model was trained with (docs/sim_clip_model.md),
  // so 0.5 is the trained presence level and scores compare with a mission's
  // min_detection_score (a probability, as the simulated detector's). Midpoint in [-1, 1].
  double score_midpoint = 0.3;
  double score_slope = 10.0;  // > 0.

  // Throws std::invalid_argument naming the first field out of its range.
  void validate() const;
};

// A forward-only open-vocabulary detector (MaskCLIP, Zhou et al. 2022): CLIP's dense features
// (the value path of the last attention layer or of the attention pool, projected into the joint
// space) are compared with the phrase's text embedding per cell; the similarity map, upsampled
// to the frame, is thresholded and the largest connected region's bounding box is returned. The
// whole frame is resized (not cropped) to the tower's resolution. Immutable; thread-safe.
class ClipDetector : public Detector {
 public:
  // Throws std::invalid_argument on bad 'options' (named with its value).
  ClipDetector(std::shared_ptr<const ClipEncoder> encoder, ClipDetectorOptions options);

  std::optional<Detection> detect(const cv::Mat& frame,
                                  std::string_view object_phrase) const override;

  // Cosine similarity of each dense cell of 'frame' (8-bit BGR) to the unit 'text_embedding':
  // a grid x grid CV_32F map.
  cv::Mat similarity_map(const cv::Mat& frame, const std::vector<float>& text_embedding) const;

 private:
  std::shared_ptr<const ClipEncoder> encoder_;
  ClipDetectorOptions options_;
};

// The box of the largest connected region of 'similarity' (a CV_32F cell map) upsampled
// bilinearly to 'frame_size', thresholded as 'options' says; its score is the peak's similarity
// calibrated by options.score_midpoint and score_slope, in (0, 1). std::nullopt when the peak is
// below options.min_peak_similarity.
std::optional<Detection> similarity_to_box(const cv::Mat& similarity, cv::Size frame_size,
                                           const ClipDetectorOptions& options);

}  // namespace vlpg

#endif  // VLPG_CORE_PERCEPTION_CLIP_CLIP_DETECTOR_H_
