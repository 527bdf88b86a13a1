#ifndef VLPG_CORE_PERCEPTION_CLIP_CLIP_ACTIVATION_H_
#define VLPG_CORE_PERCEPTION_CLIP_CLIP_ACTIVATION_H_

#include <cmath>

namespace vlpg {

// CLIP's QuickGELU: x * sigmoid(1.702 x) (openai/CLIP model.py).
inline constexpr float kQuickGeluFactor = 1.702f;

// x * sigmoid(1.702 x), written as the SIMD tiles evaluate it.
inline float quick_gelu(float x) { return x / (1.0f + std::exp(-kQuickGeluFactor * x)); }

// Cephes' single-precision exp (the polynomial Eigen's pexp uses): x = n ln2 + r with
// |r| <= ln2 / 2, ln2 split in two for an exact n ln2, exp(r) by a degree-7 polynomial.
struct ExpConstants {
  static constexpr float kMax = 88.3762626647949f;  // Above, exp overflows float.
  static constexpr float kLog2e = 1.44269504088896341f;
  static constexpr float kLn2Hi = 0.693359375f;
  static constexpr float kLn2Lo = -2.12194440e-4f;
  static constexpr float kP[6] = {1.9875691500E-4f, 1.3981999507E-3f, 8.3334519073E-3f,
                                  4.1665795894E-2f, 1.6666665459E-1f, 5.0000001201E-1f};
};

}  // namespace vlpg

#endif  // VLPG_CORE_PERCEPTION_CLIP_CLIP_ACTIVATION_H_
