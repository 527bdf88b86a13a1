#ifndef VLPG_CORE_PERCEPTION_CLIP_CLIP_PREPROCESS_H_
#define VLPG_CORE_PERCEPTION_CLIP_CLIP_PREPROCESS_H_

#include <array>
#include <opencv2/core.hpp>
#include <vector>

namespace vlpg {

// CLIP's per-channel normalization, RGB order (openai/CLIP clip/clip.py, _transform: Normalize).
inline constexpr std::array<float, 3> kClipMeanRgb = {0.48145466f, 0.4578275f, 0.40821073f};
inline constexpr std::array<float, 3> kClipStdRgb = {0.26862954f, 0.26130258f, 0.27577711f};

// An image ready for CLIP's image tower.
struct ClipImage {
  int resolution = 0;      // Side of the square image, pixels.
  std::vector<float> chw;  // 3 x resolution x resolution, RGB, CLIP-normalized, row-major.
};

// CLIP's preprocessing of the camera frame 'bgr' (CV_8UC3 BGR, or CV_8UC1 gray) for a tower of
// input side 'resolution': shorter side to 'resolution' with PIL's bicubic resize (antialiased,
// uint8 between passes), centre crop as torchvision rounds it, RGB, /255, (x - mean) / std.
// Throws std::invalid_argument naming the problem: empty image, not 8-bit, a channel count other
// than 1 or 3, 'resolution' < 1.
ClipImage clip_preprocess(const cv::Mat& bgr, int resolution);

}  // namespace vlpg

#endif  // VLPG_CORE_PERCEPTION_CLIP_CLIP_PREPROCESS_H_
