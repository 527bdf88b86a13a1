#include "server/world/world_json.h"

#include <fstream>
#include <nlohmann/json.hpp>

#include "core/map/map_io.h"
#include "server/json/strict_object.h"

namespace vlpg::server {
namespace {

using nlohmann::json;

// One object of objects.json. Keys beyond these are kept for other tools (the shipped AWS house
// names each object's "model"), so they are not rejected.
WorldObject read_object(const json& o, const std::string& path, const std::filesystem::path& file) {
  StrictObject object(o, path);
  WorldObject w;
  w.name = object.non_empty_string("name");
  w.category = object.non_empty_string("category");
  if (const json* aliases = object.optional("aliases")) {
    if (!aliases->is_array()) {
      throw JsonFieldError(JsonFault::kWrongType, object.path_of("aliases"), "aliases",
                           "an array of strings", aliases->type_name());
    }
    for (std::size_t i = 0; i < aliases->size(); ++i) {
      w.aliases.push_back(string_at((*aliases)[i], object.path_of("aliases")));
    }
  }
  w.structural = o.value("structural", false);
  StrictObject pose(object.required("pose"), object.path_of("pose"));
  w.pose = {pose.number("x"), pose.number("y"), pose.number("yaw")};
  const json& footprint = object.required("footprint");
  if (!footprint.is_array() || footprint.size() < 3) {
    throw JsonFieldError(JsonFault::kWrongType, object.path_of("footprint"), "footprint",
                         "an array of at least 3 [x, y] corners", footprint.type_name());
  }
  for (const json& p : footprint) {
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number()) {
      throw JsonFieldError(JsonFault::kWrongType, object.path_of("footprint"), "footprint",
                           "an array of [x, y] number pairs", p.type_name());
    }
    w.footprint.emplace_back(p[0].get<double>(), p[1].get<double>());
  }
  w.z_min = object.number("z_min");
  w.z_max = object.number("z_max");
  if (w.z_max < w.z_min) throw WorldFileError(file, object.path_of("z_max"), "is below z_min");
  return w;
}

}  // namespace

WorldFileError::WorldFileError(std::filesystem::path file, std::string field,
                               const std::string& message)
    : std::runtime_error(file.string() + ": " + field + " " + message),
      file_(std::move(file)),
      field_(std::move(field)) {}

WorldFileError::WorldFileError(std::filesystem::path file, const JsonFieldError& error)
    : WorldFileError(std::move(file), error.path().empty() ? "(file)" : error.path(),
                     error.description()) {}

json parse_world_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw WorldFileError(path, "(file)", "cannot be opened");
  try {
    return json::parse(in);
  } catch (const json::exception& e) {  // parse_error, or out_of_range for a number past a double.
    throw WorldFileError(path, "(file)", std::string("is not valid JSON: ") + e.what());
  }
}

std::vector<WorldObject> load_world_objects(const std::filesystem::path& path) {
  const json doc = parse_world_file(path);
  try {
    StrictObject top(doc, "");
    const json& objects = top.required("objects");
    if (!objects.is_array()) {
      throw JsonFieldError(JsonFault::kWrongType, "objects", "objects", "an array",
                           objects.type_name());
    }
    std::vector<WorldObject> out;
    for (std::size_t i = 0; i < objects.size(); ++i) {
      out.push_back(read_object(objects[i], json_element_path("objects", i), path));
    }
    return out;
  } catch (const JsonFieldError& e) {
    throw WorldFileError(path, e);
  }
}

World load_world(const std::filesystem::path& folder) {
  return {load_map_server_yaml(folder / "map.yaml"), load_world_objects(folder / "objects.json")};
}

}  // namespace vlpg::server
