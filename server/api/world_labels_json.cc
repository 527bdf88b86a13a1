#include "server/api/world_labels_json.h"

#include <fstream>

#include "core/eval/ground_truth.h"

namespace vlpg::server {
namespace {

using nlohmann::json;

// house.json groups its objects by room; a room's label sits at the mean of their poses.
json room_labels(const std::filesystem::path& spec) {
  json rooms = json::array();
  std::ifstream in(spec);
  if (!in) return rooms;
  const json doc = json::parse(in, nullptr, false);
  if (doc.is_discarded() || !doc.contains("rooms") || !doc["rooms"].is_array()) return rooms;
  for (const json& room : doc["rooms"]) {
    double x = 0.0;
    double y = 0.0;
    int n = 0;
    for (const json& o : room.value("objects", json::array())) {
      const json pose = o.value("pose", json::object());
      if (!pose.contains("x") || !pose.contains("y")) continue;
      x += pose["x"].get<double>();
      y += pose["y"].get<double>();
      ++n;
    }
    if (n > 0) rooms.push_back({{"name", room.value("room", "")}, {"x", x / n}, {"y", y / n}});
  }
  return rooms;
}

}  // namespace

json world_labels_json(const World& world, const std::filesystem::path& world_dir) {
  json objects = json::array();
  for (const WorldObject& o : world.objects) {
    if (o.structural) continue;
    const Eigen::Vector2d c = object_center(o);
    objects.push_back(
        {{"category", o.category}, {"aliases", o.aliases}, {"x", c.x()}, {"y", c.y()}});
  }
  return {{"objects", objects}, {"rooms", room_labels(world_dir / "house.json")}};
}

}  // namespace vlpg::server
