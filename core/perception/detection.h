#ifndef VLPG_CORE_PERCEPTION_DETECTION_H_
#define VLPG_CORE_PERCEPTION_DETECTION_H_

#include <string>

namespace vlpg {

// One detected object: an axis-aligned box in image pixels (inclusive bounds, u to the right,
// v down) with the detector's confidence.
struct Detection {
  int u_min = 0;       // Leftmost column, pixels.
  int v_min = 0;       // Top row, pixels.
  int u_max = 0;       // Rightmost column, pixels.
  int v_max = 0;       // Bottom row, pixels.
  double score = 0.0;  // Confidence in [0, 1].
  std::string label;   // The object phrase that was asked for.
};

// The column of the box centre, pixels: halfway between the left edge of column u_min and the
// right edge of column u_max (the bounds are inclusive, hence the + 1).
double box_centre_u(const Detection& detection);

// The paper's pixel error (Table I): how far the box centre lies from the middle of an image
// 'image_width' pixels wide, pixels.
double pixel_error_px(const Detection& detection, int image_width);

}  // namespace vlpg

#endif  // VLPG_CORE_PERCEPTION_DETECTION_H_
