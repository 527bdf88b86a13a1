#include "server/cli/suite_figure.h"

#include <algorithm>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/eval/eval_labels.h"
#include "server/cli/eval_file_error.h"

namespace vlpg::server {
namespace {

constexpr int kPlotHeight = 360;  // Pixels for SAE 0..1.
constexpr int kTop = 50;
constexpr int kLeft = 60;
constexpr int kBar = 18;  // Bar width, pixels.
constexpr int kGroupGap = 30;
constexpr int kLegend = 24;  // Pixels per legend line.
const cv::Scalar kText{40, 40, 40};
const cv::Scalar kGrid{220, 220, 220};
// One colour per method (BGR), in the paper's order.
const cv::Scalar kColours[] = {{160, 160, 160}, {80, 160, 240}, {60, 200, 120},
                               {200, 120, 40},  {150, 50, 150}, {40, 40, 200}};

int y_of(double sae) { return kTop + kPlotHeight - static_cast<int>(sae * kPlotHeight); }

}  // namespace

void write_suite_figure(const std::vector<SuiteSummary>& summaries,
                        const std::vector<std::string>& groups,
                        const std::vector<std::string>& methods,
                        const std::filesystem::path& path) {
  const int group_width = static_cast<int>(methods.size()) * kBar + kGroupGap;
  const int width = kLeft + static_cast<int>(groups.size()) * group_width + 20;
  const int height = kTop + kPlotHeight + 40 + static_cast<int>(methods.size()) * kLegend;
  cv::Mat3b image(height, std::max(width, 420), cv::Vec3b(255, 255, 255));
  cv::putText(image, "SAE over worlds (bars: mean, whiskers: 95% interval)", {kLeft, 30},
              cv::FONT_HERSHEY_SIMPLEX, 0.55, kText, 1, cv::LINE_AA);
  for (int tick = 0; tick <= 10; tick += 2) {
    const int y = y_of(tick / 10.0);
    cv::line(image, {kLeft, y}, {image.cols - 10, y}, kGrid, 1);
    char label[8];
    std::snprintf(label, sizeof(label), "%.1f", tick / 10.0);
    cv::putText(image, label, {10, y + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.45, kText, 1, cv::LINE_AA);
  }
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const int x0 = kLeft + static_cast<int>(g) * group_width + kGroupGap / 2;
    for (std::size_t m = 0; m < methods.size(); ++m) {
      const auto it = std::find_if(summaries.begin(), summaries.end(), [&](const SuiteSummary& s) {
        return s.method == methods[m] && s.group == groups[g];
      });
      if (it == summaries.end()) continue;
      const int x = x0 + static_cast<int>(m) * kBar;
      const cv::Scalar colour = kColours[m % std::size(kColours)];
      cv::rectangle(image, {x + 2, y_of(it->sae.mean)}, {x + kBar - 2, y_of(0.0)}, colour,
                    cv::FILLED);
      const int cx = x + kBar / 2;
      const int lo = y_of(std::clamp(it->sae.lower(), 0.0, 1.0));
      const int hi = y_of(std::clamp(it->sae.upper(), 0.0, 1.0));
      cv::line(image, {cx, lo}, {cx, hi}, kText, 1, cv::LINE_AA);
      cv::line(image, {cx - 3, lo}, {cx + 3, lo}, kText, 1);
      cv::line(image, {cx - 3, hi}, {cx + 3, hi}, kText, 1);
    }
    cv::putText(image, groups[g], {x0, y_of(0.0) + 20}, cv::FONT_HERSHEY_SIMPLEX, 0.45, kText, 1,
                cv::LINE_AA);
  }
  for (std::size_t m = 0; m < methods.size(); ++m) {
    const int y = kTop + kPlotHeight + 40 + static_cast<int>(m) * kLegend;
    cv::rectangle(image, {kLeft, y - 12}, {kLeft + 14, y}, kColours[m % std::size(kColours)],
                  cv::FILLED);
    cv::putText(image, method_display_name(methods[m]), {kLeft + 22, y}, cv::FONT_HERSHEY_SIMPLEX,
                0.45, kText, 1, cv::LINE_AA);
  }
  if (!cv::imwrite(path.string(), image)) {
    throw EvalFileError(path, 0, "(file)", "could not be written");
  }
}

}  // namespace vlpg::server
