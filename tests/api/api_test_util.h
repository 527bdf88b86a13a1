#ifndef VLPG_TESTS_API_API_TEST_UTIL_H_
#define VLPG_TESTS_API_API_TEST_UTIL_H_

#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <random>
#include <vector>

namespace vlpg::testing {

// A seeded random unit vector: novel against any graph of real views (cosine ~ 0).
inline std::vector<float> random_embedding(int dim, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  std::vector<float> v(static_cast<std::size_t>(dim));
  double norm = 0.0;
  for (float& x : v) {
    x = normal(rng);
    norm += static_cast<double>(x) * x;
  }
  for (float& x : v) x = static_cast<float>(x / std::sqrt(norm));
  return v;
}

inline nlohmann::json node_body(double x, double y, double theta,
                                const std::vector<float>& embedding, double stamp = 1.0) {
  return {
      {"pose", {{"x", x}, {"y", y}, {"theta", theta}}}, {"embedding", embedding}, {"stamp", stamp}};
}

}  // namespace vlpg::testing

#endif  // VLPG_TESTS_API_API_TEST_UTIL_H_
