#include "server/world/world_writer.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/map/map_io.h"
#include "core/sim/world_rasterizer.h"
#include "server/world/world_json.h"
#include "server/world/world_spec_json.h"

namespace vlpg::server {
namespace {

using nlohmann::ordered_json;

constexpr double kDecimals = 1e4;  // Written values are rounded to 4 decimals (0.1 mm).

double rounded(double v) {
  const double r = std::round(v * kDecimals) / kDecimals;
  return r == 0.0 ? 0.0 : r;  // No "-0.0".
}

ordered_json object_json(const WorldObject& o) {
  ordered_json j;
  j["name"] = o.name;
  j["category"] = o.category;
  j["aliases"] = o.aliases;
  j["structural"] = o.structural;
  j["pose"] = {{"x", rounded(o.pose.x)},
               {"y", rounded(o.pose.y)},
               {"z", rounded(o.z_min)},
               {"yaw", rounded(o.pose.theta)}};
  ordered_json footprint = ordered_json::array();
  for (const Eigen::Vector2d& p : o.footprint) {
    footprint.push_back({rounded(p.x()), rounded(p.y())});
  }
  j["footprint"] = std::move(footprint);
  j["z_min"] = rounded(o.z_min);
  j["z_max"] = rounded(o.z_max);
  return j;
}

}  // namespace

std::string world_objects_json(const World& world, const std::string& source,
                               const std::string& world_name) {
  ordered_json doc;
  doc["source"] = source;
  doc["world"] = world_name;
  doc["frame"] = "map";
  doc["units"] = "m";
  doc["objects"] = ordered_json::array();
  for (const WorldObject& o : world.objects) doc["objects"].push_back(object_json(o));
  return doc.dump(1) + "\n";
}

void write_world(const World& world, const std::filesystem::path& folder, const std::string& source,
                 const std::string& world_name) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) throw WorldFileError(folder, "(folder)", "cannot be created: " + ec.message());
  save_map_server_yaml(world.map, folder / "map.yaml");
  const std::filesystem::path objects_path = folder / "objects.json";
  std::ofstream out(objects_path, std::ios::binary);
  out << world_objects_json(world, source, world_name);
  if (!out) throw WorldFileError(objects_path, "(file)", "cannot be written");
}

World generate_world(const std::filesystem::path& spec_path, const std::filesystem::path& folder,
                     const WorldRasterOptions& options) {
  const WorldGeometry geometry = load_world_geometry(spec_path);
  World world = rasterize_world(geometry, options);
  write_world(world, folder,
              "vlpg-nav server/worlds/" + geometry.name + "/" + spec_path.filename().string(),
              geometry.name);
  return world;
}

}  // namespace vlpg::server
