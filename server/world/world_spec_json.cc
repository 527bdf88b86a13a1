#include "server/world/world_spec_json.h"

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "core/geometry/angle.h"

namespace vlpg::server {
namespace {

using nlohmann::json;

class SpecReader {
 public:
  explicit SpecReader(std::filesystem::path file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& message) const {
    throw WorldFileError(file_, field, message);
  }
  void only_keys(const json& object, const std::set<std::string>& allowed,
                 const std::string& at) const {
    if (!object.is_object()) fail(at.empty() ? "(file)" : at, "must be an object");
    for (const auto& [key, value] : object.items()) {
      if (!allowed.contains(key)) fail(at + (at.empty() ? "" : ".") + key, "is not a known key");
    }
  }
  const json& member(const json& object, const std::string& key, const std::string& at) const {
    if (!object.contains(key)) fail(at + key, "is missing");
    return object.at(key);
  }
  double number(const json& v, const std::string& field) const {
    if (!v.is_number() || !std::isfinite(v.get<double>())) fail(field, "must be a finite number");
    return v.get<double>();
  }
  std::string string(const json& v, const std::string& field) const {
    if (!v.is_string() || v.get<std::string>().empty()) fail(field, "must be a non-empty string");
    return v.get<std::string>();
  }
  Eigen::Vector2d point(const json& v, const std::string& field) const {
    if (!v.is_array() || v.size() != 2) fail(field, "must be an [x, y] pair");
    return {number(v[0], field), number(v[1], field)};
  }

  WallSegment wall(const json& w, const std::string& at) const {
    only_keys(w, {"from", "to", "thickness", "height"}, at);
    WallSegment s;
    s.from = point(member(w, "from", at + "."), at + ".from");
    s.to = point(member(w, "to", at + "."), at + ".to");
    if (s.from == s.to) fail(at + ".to", "equals from");
    if (w.contains("thickness")) s.thickness_m = number(w.at("thickness"), at + ".thickness");
    if (w.contains("height")) s.height_m = number(w.at("height"), at + ".height");
    if (!(s.thickness_m > 0.0)) fail(at + ".thickness", "must be > 0");
    if (!(s.height_m > 0.0)) fail(at + ".height", "must be > 0");
    return s;
  }

  ObjectBox object(const json& o, const std::string& at) const {
    only_keys(o, {"name", "category", "aliases", "structural", "pose", "size", "z_min", "z_max"},
              at);
    ObjectBox b;
    b.category = string(member(o, "category", at + "."), at + ".category");
    if (o.contains("name")) b.name = string(o.at("name"), at + ".name");
    if (o.contains("aliases")) {
      const json& aliases = o.at("aliases");
      if (!aliases.is_array()) fail(at + ".aliases", "must be an array of strings");
      for (const json& a : aliases) b.aliases.push_back(string(a, at + ".aliases"));
    }
    if (o.contains("structural")) {
      if (!o.at("structural").is_boolean()) fail(at + ".structural", "must be true or false");
      b.structural = o.at("structural").get<bool>();
    }
    const json& pose = member(o, "pose", at + ".");
    only_keys(pose, {"x", "y", "yaw_deg"}, at + ".pose");
    b.pose = {number(member(pose, "x", at + ".pose."), at + ".pose.x"),
              number(member(pose, "y", at + ".pose."), at + ".pose.y"),
              wrap_angle(deg_to_rad(
                  number(member(pose, "yaw_deg", at + ".pose."), at + ".pose.yaw_deg")))};
    const Eigen::Vector2d size = point(member(o, "size", at + "."), at + ".size");
    if (!(size.x() > 0.0) || !(size.y() > 0.0)) fail(at + ".size", "must be two lengths > 0");
    b.width_m = size.x();
    b.depth_m = size.y();
    b.z_min = number(member(o, "z_min", at + "."), at + ".z_min");
    b.z_max = number(member(o, "z_max", at + "."), at + ".z_max");
    if (b.z_max < b.z_min) fail(at + ".z_max", "is below z_min");
    return b;
  }

 private:
  std::filesystem::path file_;
};

json parse_file(const SpecReader& reader, const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) reader.fail("(file)", "cannot be opened");
  try {
    return json::parse(in);
  } catch (const json::parse_error& e) {
    reader.fail("(file)", std::string("is not valid JSON: ") + e.what());
  }
}

// "bar stool" #2 -> "bar_stool_2".
std::string default_name(const std::string& category, int n) {
  std::string name = category;
  for (char& c : name) c = c == ' ' ? '_' : c;
  return name + "_" + std::to_string(n);
}

}  // namespace

WorldGeometry load_world_geometry(const std::filesystem::path& path) {
  const SpecReader reader(path);
  const json doc = parse_file(reader, path);
  reader.only_keys(doc, {"name", "description", "walls", "rooms"}, "");
  WorldGeometry geometry;
  geometry.name = reader.string(reader.member(doc, "name", ""), "name");
  const json& walls = reader.member(doc, "walls", "");
  if (!walls.is_array()) reader.fail("walls", "must be an array");
  for (std::size_t i = 0; i < walls.size(); ++i) {
    geometry.walls.push_back(reader.wall(walls[i], "walls[" + std::to_string(i) + "]"));
  }
  const json& rooms = reader.member(doc, "rooms", "");
  if (!rooms.is_array()) reader.fail("rooms", "must be an array");
  std::map<std::string, int> per_category;
  std::set<std::string> names;
  for (std::size_t r = 0; r < rooms.size(); ++r) {
    const std::string at = "rooms[" + std::to_string(r) + "]";
    reader.only_keys(rooms[r], {"room", "objects"}, at);
    reader.string(reader.member(rooms[r], "room", at + "."), at + ".room");
    const json& objects = reader.member(rooms[r], "objects", at + ".");
    if (!objects.is_array()) reader.fail(at + ".objects", "must be an array");
    for (std::size_t i = 0; i < objects.size(); ++i) {
      const std::string object_at = at + ".objects[" + std::to_string(i) + "]";
      ObjectBox box = reader.object(objects[i], object_at);
      const int n = ++per_category[box.category];
      if (box.name.empty()) box.name = default_name(box.category, n);
      if (!names.insert(box.name).second) reader.fail(object_at + ".name", "repeats " + box.name);
      geometry.objects.push_back(std::move(box));
    }
  }
  return geometry;
}

}  // namespace vlpg::server
