#include "core/graph/dbscan.h"

#include "core/options/option_checks.h"

namespace vlpg {
namespace {

// Neighbourhoods in ascending index order (the point itself included), as scikit-learn's
// radius_neighbors with a brute-force metric returns them.
std::vector<std::vector<int>> neighbourhoods(std::span<const Eigen::Vector4d> points, double eps) {
  const int n = static_cast<int>(points.size());
  const double eps2 = eps * eps;
  std::vector<std::vector<int>> out(points.size());
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if ((points[i] - points[j]).squaredNorm() <= eps2) out[i].push_back(j);
    }
  }
  return out;
}

}  // namespace

void DbscanOptions::validate() const {
  const OptionChecks checks("DbscanOptions");
  checks.positive(eps, "eps");
  checks.require(min_samples >= 1, "min_samples", min_samples, ">= 1");
}

std::vector<int> dbscan(std::span<const Eigen::Vector4d> points, const DbscanOptions& options) {
  options.validate();
  const std::vector<std::vector<int>> neighbours = neighbourhoods(points, options.eps);
  std::vector<bool> is_core(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    is_core[i] = static_cast<int>(neighbours[i].size()) >= options.min_samples;
  }
  // Depth-first expansion with an explicit stack, in the order scikit-learn's dbscan_inner
  // uses, so that border points shared by two clusters get the same label as there.
  std::vector<int> labels(points.size(), kDbscanNoise);
  std::vector<int> stack;
  int next_label = 0;
  for (std::size_t seed = 0; seed < points.size(); ++seed) {
    if (labels[seed] != kDbscanNoise || !is_core[seed]) continue;
    std::size_t i = seed;
    while (true) {
      if (labels[i] == kDbscanNoise) {
        labels[i] = next_label;
        if (is_core[i]) {
          for (const int v : neighbours[i]) {
            if (labels[v] == kDbscanNoise) stack.push_back(v);
          }
        }
      }
      if (stack.empty()) break;
      i = static_cast<std::size_t>(stack.back());
      stack.pop_back();
    }
    ++next_label;
  }
  return labels;
}

}  // namespace vlpg
