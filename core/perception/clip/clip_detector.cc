#include "core/perception/clip/clip_detector.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <utility>

#include "core/options/option_checks.h"
#include "core/perception/clip/clip_preprocess.h"

namespace vlpg {
namespace {

// The whole 'frame' resized to 'resolution' square, RGB, CLIP-normalised.
ClipImage frame_image(const cv::Mat& frame, int resolution) {
  if (frame.empty() || frame.type() != CV_8UC3) {
    throw std::invalid_argument("ClipDetector needs a non-empty 8-bit BGR frame, got type " +
                                std::to_string(frame.type()) + " of " + std::to_string(frame.cols) +
                                "x" + std::to_string(frame.rows));
  }
  cv::Mat resized;
  const bool shrinking = frame.cols > resolution || frame.rows > resolution;
  cv::resize(frame, resized, cv::Size(resolution, resolution), 0, 0,
             shrinking ? cv::INTER_AREA : cv::INTER_CUBIC);
  ClipImage image{resolution, std::vector<float>(size_t{3} * resolution * resolution)};
  const size_t plane = size_t{1} * resolution * resolution;
  for (int y = 0; y < resolution; ++y) {
    const auto* row = resized.ptr<cv::Vec3b>(y);
    for (int x = 0; x < resolution; ++x) {
      for (int c = 0; c < 3; ++c) {  // RGB channel c is BGR channel 2 - c.
        const float value = static_cast<float>(row[x][2 - c]) / 255.0f;
        image.chw[c * plane + static_cast<size_t>(y) * resolution + x] =
            (value - kClipMeanRgb[c]) / kClipStdRgb[c];
      }
    }
  }
  return image;
}

}  // namespace

void ClipDetectorOptions::validate() const {
  const OptionChecks checks("ClipDetectorOptions");
  checks.require(relative_threshold > 0.0 && relative_threshold < 1.0, "relative_threshold",
                 relative_threshold, "in (0, 1)");
  checks.require(min_peak_similarity >= -1.0 && min_peak_similarity <= 1.0, "min_peak_similarity",
                 min_peak_similarity, "in [-1, 1]");
  checks.require(score_midpoint >= -1.0 && score_midpoint <= 1.0, "score_midpoint", score_midpoint,
                 "in [-1, 1]");
  checks.require(std::isfinite(score_slope) && score_slope > 0.0, "score_slope", score_slope,
                 "> 0");
  if (prompt.find("{}") == std::string::npos) {
    checks.fail("prompt", "\"" + prompt + "\" has no {} for the phrase");
  }
}

ClipDetector::ClipDetector(std::shared_ptr<const ClipEncoder> encoder, ClipDetectorOptions options)
    : encoder_(std::move(encoder)), options_(validated(options)) {
  if (encoder_ == nullptr) throw std::invalid_argument("ClipDetector needs an encoder");
}

cv::Mat ClipDetector::similarity_map(const cv::Mat& frame,
                                     const std::vector<float>& text_embedding) const {
  const ClipModel& model = encoder_->model();
  RowMatrix cells = model.dense_features(frame_image(frame, model.config().image_resolution));
  cells.rowwise().normalize();
  const Eigen::Map<const Eigen::VectorXf> text(text_embedding.data(),
                                               static_cast<Eigen::Index>(text_embedding.size()));
  const Eigen::VectorXf similarity = cells * text;
  const int grid = model.dense_grid();
  cv::Mat map(grid, grid, CV_32F);
  std::copy(similarity.data(), similarity.data() + similarity.size(), map.ptr<float>());
  return map;
}

std::optional<Detection> ClipDetector::detect(const cv::Mat& frame,
                                              std::string_view object_phrase) const {
  std::string text = options_.prompt;
  text.replace(text.find("{}"), 2, object_phrase);
  std::optional<Detection> detection =
      similarity_to_box(similarity_map(frame, encoder_->encode_text(text)), frame.size(), options_);
  if (detection) detection->label = std::string(object_phrase);
  return detection;
}

std::optional<Detection> similarity_to_box(const cv::Mat& similarity, cv::Size frame_size,
                                           const ClipDetectorOptions& options) {
  double low = 0.0, high = 0.0;
  cv::minMaxLoc(similarity, &low, &high);
  if (high < options.min_peak_similarity) return std::nullopt;
  cv::Mat upsampled;
  cv::resize(similarity, upsampled, frame_size, 0, 0, cv::INTER_LINEAR);
  const double threshold = low + options.relative_threshold * (high - low);
  const cv::Mat mask = upsampled >= threshold;
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  int best = 0;
  for (int label = 1; label < count; ++label) {
    if (best == 0 ||
        stats.at<int>(label, cv::CC_STAT_AREA) > stats.at<int>(best, cv::CC_STAT_AREA)) {
      best = label;
    }
  }
  if (best == 0) return std::nullopt;  // Only when the map holds NaNs.
  Detection detection;
  detection.u_min = stats.at<int>(best, cv::CC_STAT_LEFT);
  detection.v_min = stats.at<int>(best, cv::CC_STAT_TOP);
  detection.u_max = detection.u_min + stats.at<int>(best, cv::CC_STAT_WIDTH) - 1;
  detection.v_max = detection.v_min + stats.at<int>(best, cv::CC_STAT_HEIGHT) - 1;
  // Not the region's mean similarity: the region is cut at the middle of the map's range, so its
  // mean sits far below the trained presence level (0.0-0.2 for a coffee table in plain view)
  // and no mission threshold on the probability scale would ever be met.
  detection.score = 1.0 / (1.0 + std::exp(-options.score_slope * (high - options.score_midpoint)));
  return detection;
}

}  // namespace vlpg
