#include "server/world/world_spec_json.h"

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "core/geometry/angle.h"
#include "server/json/strict_object.h"

namespace vlpg::server {
namespace {

using nlohmann::json;

[[noreturn]] void reject(const std::string& path, const char* expected, const json& got) {
  throw JsonFieldError(JsonFault::kWrongType, path, "", expected, got.type_name());
}

Eigen::Vector2d point(const json& v, const std::string& path) {
  if (!v.is_array() || v.size() != 2) reject(path, "an [x, y] pair", v);
  return {finite_number_at(v[0], path), finite_number_at(v[1], path)};
}

const json& array_member(StrictObject& object, const char* key) {
  const json& v = object.required(key);
  if (!v.is_array()) reject(object.path_of(key), "an array", v);
  return v;
}

// A rule between fields, raised as the loader raises every other fault.
[[noreturn]] void fail(const std::filesystem::path& file, const std::string& field,
                       const std::string& message) {
  throw WorldFileError(file, field, message);
}

WallSegment read_wall(const json& w, const std::string& at, const std::filesystem::path& file) {
  StrictObject wall(w, at);
  wall.allow_only({"from", "to", "thickness", "height"});
  WallSegment s;
  s.from = point(wall.required("from"), wall.path_of("from"));
  s.to = point(wall.required("to"), wall.path_of("to"));
  if (s.from == s.to) fail(file, wall.path_of("to"), "equals from");
  if (const json* t = wall.optional("thickness")) {
    s.thickness_m = finite_number_at(*t, wall.path_of("thickness"));
  }
  if (const json* h = wall.optional("height")) {
    s.height_m = finite_number_at(*h, wall.path_of("height"));
  }
  if (!(s.thickness_m > 0.0)) fail(file, wall.path_of("thickness"), "must be > 0");
  if (!(s.height_m > 0.0)) fail(file, wall.path_of("height"), "must be > 0");
  return s;
}

ObjectBox read_object(const json& o, const std::string& at, const std::filesystem::path& file) {
  StrictObject object(o, at);
  object.allow_only(
      {"name", "category", "aliases", "structural", "pose", "size", "z_min", "z_max"});
  ObjectBox b;
  b.category = object.non_empty_string("category");
  if (const json* name = object.optional("name")) {
    b.name = non_empty_string_at(*name, object.path_of("name"));
  }
  if (const json* aliases = object.optional("aliases")) {
    if (!aliases->is_array()) reject(object.path_of("aliases"), "an array of strings", *aliases);
    for (const json& a : *aliases)
      b.aliases.push_back(non_empty_string_at(a, object.path_of("aliases")));
  }
  if (const json* structural = object.optional("structural")) {
    b.structural = boolean_at(*structural, object.path_of("structural"));
  }
  StrictObject pose(object.required("pose"), object.path_of("pose"));
  pose.allow_only({"x", "y", "yaw_deg"});
  b.pose = {pose.number("x"), pose.number("y"), wrap_angle(deg_to_rad(pose.number("yaw_deg")))};
  const Eigen::Vector2d size = point(object.required("size"), object.path_of("size"));
  if (!(size.x() > 0.0) || !(size.y() > 0.0)) {
    fail(file, object.path_of("size"), "must be two lengths > 0");
  }
  b.width_m = size.x();
  b.depth_m = size.y();
  b.z_min = object.number("z_min");
  b.z_max = object.number("z_max");
  if (b.z_max < b.z_min) fail(file, object.path_of("z_max"), "is below z_min");
  return b;
}

// "bar stool" #2 -> "bar_stool_2".
std::string default_name(const std::string& category, int n) {
  std::string name = category;
  for (char& c : name) c = c == ' ' ? '_' : c;
  return name + "_" + std::to_string(n);
}

}  // namespace

WorldGeometry load_world_geometry(const std::filesystem::path& path) {
  const json doc = parse_world_file(path);
  try {
    StrictObject top(doc, "");
    top.allow_only({"name", "description", "walls", "rooms"});
    WorldGeometry geometry;
    geometry.name = top.non_empty_string("name");
    const json& walls = array_member(top, "walls");
    for (std::size_t i = 0; i < walls.size(); ++i) {
      geometry.walls.push_back(read_wall(walls[i], json_element_path("walls", i), path));
    }
    const json& rooms = array_member(top, "rooms");
    std::map<std::string, int> per_category;
    std::set<std::string> names;
    for (std::size_t r = 0; r < rooms.size(); ++r) {
      StrictObject room(rooms[r], json_element_path("rooms", r));
      room.allow_only({"room", "objects"});
      room.non_empty_string("room");
      const json& objects = array_member(room, "objects");
      for (std::size_t i = 0; i < objects.size(); ++i) {
        const std::string object_at = json_element_path(room.path_of("objects"), i);
        ObjectBox box = read_object(objects[i], object_at, path);
        const int n = ++per_category[box.category];
        if (box.name.empty()) box.name = default_name(box.category, n);
        if (!names.insert(box.name).second) fail(path, object_at + ".name", "repeats " + box.name);
        geometry.objects.push_back(std::move(box));
      }
    }
    return geometry;
  } catch (const JsonFieldError& e) {
    throw WorldFileError(path, e);
  }
}

}  // namespace vlpg::server
