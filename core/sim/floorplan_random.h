#ifndef VLPG_CORE_SIM_FLOORPLAN_RANDOM_H_
#define VLPG_CORE_SIM_FLOORPLAN_RANDOM_H_

#include <cstdint>
#include <random>

namespace vlpg {

// The floor-plan generator's draws. std::uniform_*_distribution differ between standard
// libraries; these use only mt19937_64's specified output, so a seed gives the same world
// everywhere.
class FloorplanRandom {
 public:
  explicit FloorplanRandom(std::uint64_t seed) : engine_(seed) {}

  // Uniform in [lo, hi).
  double uniform(double lo, double hi) {
    const double unit = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
    return lo + (hi - lo) * unit;
  }
  // Uniform integer in [lo, hi]; lo when hi < lo.
  int integer(int lo, int hi) {
    if (hi <= lo) return lo;
    return lo + static_cast<int>(engine_() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  bool chance(double probability) { return uniform(0.0, 1.0) < probability; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace vlpg

#endif  // VLPG_CORE_SIM_FLOORPLAN_RANDOM_H_
