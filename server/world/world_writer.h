#ifndef VLPG_SERVER_WORLD_WORLD_WRITER_H_
#define VLPG_SERVER_WORLD_WORLD_WRITER_H_

#include <filesystem>
#include <string>

#include "core/sim/world.h"
#include "core/sim/world_rasterizer_options.h"

namespace vlpg::server {

// The objects.json text of 'world' in the format of ../shared/worlds/README.md (as
// aws_small_house/objects.json: 1-space indent, metres and radians rounded to 0.1 mm / 1e-4 rad,
// pose.z = z_min), with "source" and "world" naming where it came from.
std::string world_objects_json(const World& world, const std::string& source,
                               const std::string& world_name);

// Writes 'world' into 'folder' (created if missing): map.yaml + map.pgm (map_saver format) and
// objects.json. Throws WorldFileError naming a file that cannot be written.
void write_world(const World& world, const std::filesystem::path& folder, const std::string& source,
                 const std::string& world_name);

// Reads the geometry spec 'spec_path' (house.json), rasterizes it and writes the world folder
// 'folder'; returns the world. What `vlpg-nav world generate` runs; regenerating the shipped
// default world is generate_world("server/worlds/two_bedroom_house/house.json",
// "server/worlds/two_bedroom_house").
World generate_world(const std::filesystem::path& spec_path, const std::filesystem::path& folder,
                     const WorldRasterOptions& options = {});

}  // namespace vlpg::server

#endif  // VLPG_SERVER_WORLD_WORLD_WRITER_H_
