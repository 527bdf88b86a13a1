#ifndef VLPG_CORE_GEOMETRY_POSE2_FORMAT_H_
#define VLPG_CORE_GEOMETRY_POSE2_FORMAT_H_

#include <string>

#include "core/geometry/pose2.h"

namespace vlpg {

// "(x, y, heading deg)" with centimetres and whole degrees, for messages and logs.
std::string to_string(const Pose2& p);

}  // namespace vlpg

#endif  // VLPG_CORE_GEOMETRY_POSE2_FORMAT_H_
