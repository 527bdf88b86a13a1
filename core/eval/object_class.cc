#include "core/eval/object_class.h"

#include <algorithm>

namespace vlpg {

std::string_view to_string(SizeClass size) {
  switch (size) {
    case SizeClass::kSmall:
      return "small";
    case SizeClass::kMedium:
      return "medium";
    case SizeClass::kLarge:
      return "large";
  }
  return "unknown";
}

std::string_view to_string(HeightClass height) {
  switch (height) {
    case HeightClass::kFloor:
      return "floor";
    case HeightClass::kRaised:
      return "raised";
    case HeightClass::kHigh:
      return "high";
  }
  return "unknown";
}

SizeClass size_class(const WorldObject& object, const ObjectClassOptions& options) {
  double longest = 0.0;
  const auto& p = object.footprint;
  if (p.size() < 2) return SizeClass::kSmall;
  for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
    longest = std::max(longest, (p[i] - p[j]).norm());
  }
  if (longest < options.small_below_m) return SizeClass::kSmall;
  return longest < options.large_from_m ? SizeClass::kMedium : SizeClass::kLarge;
}

HeightClass height_class(const WorldObject& object, const ObjectClassOptions& options) {
  if (object.z_min >= options.high_from_m) return HeightClass::kHigh;
  return object.z_min >= options.raised_from_m ? HeightClass::kRaised : HeightClass::kFloor;
}

}  // namespace vlpg
