#ifndef VLPG_CORE_EVAL_OBJECT_CLASS_H_
#define VLPG_CORE_EVAL_OBJECT_CLASS_H_

#include <string_view>

#include "core/sim/world_object.h"

namespace vlpg {

// How an object's results are grouped: by its size and by where it stands.
enum class SizeClass { kSmall, kMedium, kLarge };
enum class HeightClass { kFloor, kRaised, kHigh };

struct ObjectClassOptions {
  double small_below_m = 0.5;  // Longest footprint side below this: small, metres.
  double large_from_m = 1.2;   // ... from this on: large, metres, > small_below_m.
  double raised_from_m = 0.3;  // z_min from this on: on furniture (a floor object below).
  double high_from_m = 1.0;    // z_min from this on: high (wall-mounted, on top shelves).
};

// "small", "medium", "large".
std::string_view to_string(SizeClass size);
// "floor", "raised" (on furniture, low on a wall), "high".
std::string_view to_string(HeightClass height);

// By the longest side of 'object's footprint (its pose's position alone: small).
SizeClass size_class(const WorldObject& object, const ObjectClassOptions& options = {});
// By 'object.z_min'.
HeightClass height_class(const WorldObject& object, const ObjectClassOptions& options = {});

}  // namespace vlpg

#endif  // VLPG_CORE_EVAL_OBJECT_CLASS_H_
