#ifndef VLPG_SERVER_API_WORLD_LABELS_JSON_H_
#define VLPG_SERVER_API_WORLD_LABELS_JSON_H_

#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/sim/world.h"

namespace vlpg::server {

// What the dashboard labels and lists as askable, for GET /api/v1/graph:
// {"objects": [{"category", "aliases", "x", "y"}] (the world's non-structural objects at their
// footprint centroids), "rooms": [{"name", "x", "y"}] (the rooms of <world_dir>/house.json at
// the mean of their objects' positions; none without that file)}.
nlohmann::json world_labels_json(const World& world, const std::filesystem::path& world_dir);

}  // namespace vlpg::server

#endif  // VLPG_SERVER_API_WORLD_LABELS_JSON_H_
