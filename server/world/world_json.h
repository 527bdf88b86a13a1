#ifndef VLPG_SERVER_WORLD_WORLD_JSON_H_
#define VLPG_SERVER_WORLD_WORLD_JSON_H_

#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/map/occupancy_grid.h"
#include "core/sim/world.h"
#include "server/json/strict_object.h"

namespace vlpg::server {

// A world file that could not be used; names the file and the JSON field at fault.
class WorldFileError : public std::runtime_error {
 public:
  WorldFileError(std::filesystem::path file, std::string field, const std::string& message);
  // The field 'error' names in 'file'; the document itself is "(file)".
  WorldFileError(std::filesystem::path file, const JsonFieldError& error);
  const std::filesystem::path& file() const { return file_; }
  const std::string& field() const { return field_; }

 private:
  std::filesystem::path file_;
  std::string field_;
};

// The JSON document in 'path'; throws WorldFileError ("(file)") when unreadable or not JSON.
nlohmann::json parse_world_file(const std::filesystem::path& path);

// Reads 'path' (objects.json: {"objects": [{name, category, aliases, structural, pose {x, y,
// yaw}, footprint [[x, y] ...], z_min, z_max}]}); throws WorldFileError.
std::vector<WorldObject> load_world_objects(const std::filesystem::path& path);

// Loads a world folder: map.yaml (+ its PGM) and objects.json.
World load_world(const std::filesystem::path& folder);

}  // namespace vlpg::server

#endif  // VLPG_SERVER_WORLD_WORLD_JSON_H_
