#ifndef VLPG_CORE_PERCEPTION_CLIP_PIL_BICUBIC_RESIZE_H_
#define VLPG_CORE_PERCEPTION_CLIP_PIL_BICUBIC_RESIZE_H_

#include <opencv2/core.hpp>

namespace vlpg {

// Pillow's Image.resize('size', Image.BICUBIC) of the 8-bit image 'src' (1 to 4 channels, each
// resized on its own), which CLIP's preprocessing was trained with. Unlike cv::resize(INTER_CUBIC)
// (a = -0.75, a fixed 4-tap kernel) this is Keys' cubic convolution with a = -0.5 whose support
// widens with the downscale factor (antialiasing), coefficients in 22-bit fixed point, a horizontal
// then a vertical pass, each rounded and clamped to uint8 (Pillow's libImaging/Resample.c).
// Throws std::invalid_argument for an empty or non-8-bit 'src' or a non-positive 'size'.
cv::Mat pil_bicubic_resize(const cv::Mat& src, cv::Size size);

// Pillow's bicubic kernel (a = -0.5) at 'x', in input pixels.
double pil_bicubic_kernel(double x);

}  // namespace vlpg

#endif  // VLPG_CORE_PERCEPTION_CLIP_PIL_BICUBIC_RESIZE_H_
