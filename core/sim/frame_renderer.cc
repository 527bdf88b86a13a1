#include "core/sim/frame_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include "core/options/option_checks.h"
#include "core/sim/category_palette.h"

namespace vlpg {
namespace {

cv::Vec3b mix(const cv::Vec3b& a, const cv::Vec3b& b, double t) {
  cv::Vec3b out;
  for (int c = 0; c < 3; ++c) {
    out[c] = cv::saturate_cast<std::uint8_t>((1.0 - t) * a[c] + t * b[c]);
  }
  return out;
}

cv::Vec3b shade(const cv::Vec3b& color, double depth_m, const FrameStyle& style) {
  const double t = std::clamp(depth_m / style.shade_range_m, 0.0, 1.0);
  const double brightness = 1.0 - t * (1.0 - style.far_brightness);
  return mix(cv::Vec3b(0, 0, 0), color, brightness);
}

void paint_background(cv::Mat& image, const FrameStyle& style) {
  const int horizon = static_cast<int>(std::lround(style.horizon_row_fraction * image.rows));
  for (int v = 0; v < image.rows; ++v) {
    const cv::Vec3b color =
        v < horizon
            ? mix(style.ceiling_top, style.ceiling_horizon, (v + 0.5) / std::max(horizon, 1))
            : mix(style.floor_horizon, style.floor_bottom,
                  (v - horizon + 0.5) / std::max(image.rows - horizon, 1));
    image.row(v).setTo(cv::Scalar(color[0], color[1], color[2]));
  }
}

constexpr std::int32_t kBackground = -2;  // Owner of ceiling and floor pixels.

// Darkens the pixels where the surface changes from the pixel's left or upper neighbour.
void outline_edges(cv::Mat& image, const cv::Mat1i& owner, const cv::Mat1f& depth,
                   const FrameStyle& style) {
  const auto differs = [&](int v0, int u0, int v1, int u1) {
    const std::int32_t a = owner(v0, u0);
    const std::int32_t b = owner(v1, u1);
    if (a != b) return true;
    return a != kBackground && std::abs(depth(v0, u0) - depth(v1, u1)) > style.edge_depth_jump_m;
  };
  for (int v = 0; v < image.rows; ++v) {
    for (int u = 0; u < image.cols; ++u) {
      if ((u > 0 && differs(v, u, v, u - 1)) || (v > 0 && differs(v, u, v - 1, u))) {
        cv::Vec3b& pixel = image.at<cv::Vec3b>(v, u);
        pixel = mix(cv::Vec3b(0, 0, 0), pixel, style.edge_brightness);
      }
    }
  }
}

}  // namespace

void FrameStyle::validate() const {
  const OptionChecks checks("FrameStyle");
  checks.require(std::isfinite(horizon_row_fraction) && horizon_row_fraction >= 0.0 &&
                     horizon_row_fraction <= 1.0,
                 "horizon_row_fraction", horizon_row_fraction, "in [0, 1]");
  checks.positive(shade_range_m, "shade_range_m");
  checks.require(std::isfinite(edge_brightness) && edge_brightness > 0.0 && edge_brightness <= 1.0,
                 "edge_brightness", edge_brightness, "in (0, 1]");
  checks.positive(edge_depth_jump_m, "edge_depth_jump_m");
  checks.require(std::isfinite(far_brightness) && far_brightness > 0.0 && far_brightness <= 1.0,
                 "far_brightness", far_brightness, "in (0, 1]");
}

cv::Mat render_frame(const CameraView& view, std::span<const ColumnSpan> spans, const World& world,
                     const FrameStyle& style) {
  style.validate();
  cv::Mat image(view.image_height, view.image_width, CV_8UC3);
  paint_background(image, style);
  cv::Mat1i owner(image.rows, image.cols, kBackground);
  cv::Mat1f depth(image.rows, image.cols, 0.0f);
  for (const ColumnSpan& span : spans) {
    if (span.u < 0 || span.u >= view.image_width || span.v_begin < 0 ||
        span.v_end > view.image_height || span.v_begin > span.v_end ||
        span.object >= static_cast<std::int32_t>(world.objects.size()) ||
        (span.object < 0 && span.object != kNoObjectHit)) {
      throw std::invalid_argument("render_frame: span at column " + std::to_string(span.u) +
                                  " rows [" + std::to_string(span.v_begin) + ", " +
                                  std::to_string(span.v_end) + ") object " +
                                  std::to_string(span.object) + " is outside the image or world");
    }
    const cv::Vec3b base =
        span.object == kNoObjectHit
            ? style.wall
            : category_color(world.objects[static_cast<std::size_t>(span.object)].category);
    const cv::Vec3b color = shade(base, span.depth_m, style);
    for (int v = span.v_begin; v < span.v_end; ++v) {
      image.at<cv::Vec3b>(v, span.u) = color;
      owner(v, span.u) = span.object;
      depth(v, span.u) = static_cast<float>(span.depth_m);
    }
  }
  if (style.edge_brightness < 1.0) outline_edges(image, owner, depth, style);
  if (style.draw_boxes) {
    for (const VisibleObject& seen : view.objects) {
      if (seen.object < 0 || seen.object >= static_cast<std::int32_t>(world.objects.size())) {
        continue;
      }
      draw_box(image, seen.u_min, seen.v_min, seen.u_max, seen.v_max,
               world.objects[static_cast<std::size_t>(seen.object)].category);
    }
  }
  return image;
}

void draw_box(cv::Mat& image, int u_min, int v_min, int u_max, int v_max, const std::string& label,
              const cv::Vec3b& color) {
  const cv::Scalar line(color[0], color[1], color[2]);
  cv::rectangle(image, cv::Point(u_min, v_min), cv::Point(u_max, v_max), line, 1);
  if (label.empty()) return;
  constexpr double kFontScale = 0.4;
  int baseline = 0;
  const cv::Size size = cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, kFontScale, 1, &baseline);
  const int y = v_min - 3 >= size.height ? v_min - 3 : v_min + size.height + 2;
  cv::putText(image, label, cv::Point(u_min + 2, y), cv::FONT_HERSHEY_SIMPLEX, kFontScale, line, 1,
              cv::LINE_AA);
}

}  // namespace vlpg
