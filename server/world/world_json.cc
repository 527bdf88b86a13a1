#include "server/world/world_json.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/map/map_io.h"

namespace vlpg::server {
namespace {

using nlohmann::json;

class Reader {
 public:
  explicit Reader(std::filesystem::path file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& message) const {
    throw WorldFileError(file_, field, message);
  }
  const json& member(const json& object, const std::string& key, const std::string& at) const {
    if (!object.is_object() || !object.contains(key)) fail(at + key, "is missing");
    return object.at(key);
  }
  double number(const json& object, const std::string& key, const std::string& at) const {
    const json& v = member(object, key, at);
    if (!v.is_number() || !std::isfinite(v.get<double>()))
      fail(at + key, "must be a finite number");
    return v.get<double>();
  }
  std::string string(const json& object, const std::string& key, const std::string& at) const {
    const json& v = member(object, key, at);
    if (!v.is_string() || v.get<std::string>().empty())
      fail(at + key, "must be a non-empty string");
    return v.get<std::string>();
  }

  WorldObject object(const json& o, const std::string& at) const {
    WorldObject w;
    w.name = string(o, "name", at);
    w.category = string(o, "category", at);
    if (o.contains("aliases")) {
      const json& aliases = o.at("aliases");
      if (!aliases.is_array()) fail(at + "aliases", "must be an array of strings");
      for (const json& a : aliases) {
        if (!a.is_string()) fail(at + "aliases", "must be an array of strings");
        w.aliases.push_back(a.get<std::string>());
      }
    }
    w.structural = o.value("structural", false);
    const json& pose = member(o, "pose", at);
    w.pose = {number(pose, "x", at + "pose."), number(pose, "y", at + "pose."),
              number(pose, "yaw", at + "pose.")};
    const json& footprint = member(o, "footprint", at);
    if (!footprint.is_array() || footprint.size() < 3) {
      fail(at + "footprint", "must be an array of at least 3 [x, y] corners");
    }
    for (const json& p : footprint) {
      if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number()) {
        fail(at + "footprint", "corners must be [x, y] number pairs");
      }
      w.footprint.emplace_back(p[0].get<double>(), p[1].get<double>());
    }
    w.z_min = number(o, "z_min", at);
    w.z_max = number(o, "z_max", at);
    if (w.z_max < w.z_min) fail(at + "z_max", "is below z_min");
    return w;
  }

 private:
  std::filesystem::path file_;
};

}  // namespace

WorldFileError::WorldFileError(std::filesystem::path file, std::string field,
                               const std::string& message)
    : std::runtime_error(file.string() + ": " + field + " " + message),
      file_(std::move(file)),
      field_(std::move(field)) {}

std::vector<WorldObject> load_world_objects(const std::filesystem::path& path) {
  const Reader reader(path);
  std::ifstream in(path);
  if (!in) reader.fail("(file)", "cannot be opened");
  json doc;
  try {
    doc = json::parse(in);
  } catch (const json::parse_error& e) {
    reader.fail("(file)", std::string("is not valid JSON: ") + e.what());
  }
  const json& objects = reader.member(doc, "objects", "");
  if (!objects.is_array()) reader.fail("objects", "must be an array");
  std::vector<WorldObject> out;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    out.push_back(reader.object(objects[i], "objects[" + std::to_string(i) + "]."));
  }
  return out;
}

World load_world(const std::filesystem::path& folder) {
  return {load_map_server_yaml(folder / "map.yaml"), load_world_objects(folder / "objects.json")};
}

}  // namespace vlpg::server
