#include "server/world/world_spec_writer.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/geometry/angle.h"

namespace vlpg::server {
namespace {

using nlohmann::ordered_json;

double rounded(double v) {
  const double r = std::round(v * 1e4) / 1e4;
  return r == 0.0 ? 0.0 : r;  // No "-0.0".
}

ordered_json point(const Eigen::Vector2d& p) { return {rounded(p.x()), rounded(p.y())}; }

ordered_json object_json(const ObjectBox& b) {
  ordered_json j;
  j["name"] = b.name;
  j["category"] = b.category;
  if (!b.aliases.empty()) j["aliases"] = b.aliases;
  if (b.structural) j["structural"] = true;
  j["pose"] = {{"x", rounded(b.pose.x)},
               {"y", rounded(b.pose.y)},
               {"yaw_deg", rounded(rad_to_deg(b.pose.theta))}};
  j["size"] = {rounded(b.width_m), rounded(b.depth_m)};
  j["z_min"] = rounded(b.z_min);
  j["z_max"] = rounded(b.z_max);
  return j;
}

}  // namespace

std::string floorplan_spec_json(const Floorplan& plan, const std::string& description) {
  ordered_json doc;
  doc["name"] = plan.geometry.name;
  doc["description"] = description;
  doc["walls"] = ordered_json::array();
  for (const WallSegment& w : plan.geometry.walls) {
    doc["walls"].push_back({{"from", point(w.from)},
                            {"to", point(w.to)},
                            {"thickness", rounded(w.thickness_m)},
                            {"height", rounded(w.height_m)}});
  }
  doc["rooms"] = ordered_json::array();
  for (std::size_t r = 0; r < plan.rooms.size(); ++r) {
    ordered_json objects = ordered_json::array();
    for (std::size_t i = 0; i < plan.geometry.objects.size(); ++i) {
      if (plan.room_of_object[i] == static_cast<int>(r)) {
        objects.push_back(object_json(plan.geometry.objects[i]));
      }
    }
    doc["rooms"].push_back({{"room", plan.rooms[r].name}, {"objects", std::move(objects)}});
  }
  return doc.dump(1) + "\n";
}

}  // namespace vlpg::server
