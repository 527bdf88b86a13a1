#ifndef VLPG_SERVER_FOXGLOVE_FOXGLOVE_SCENE_H_
#define VLPG_SERVER_FOXGLOVE_FOXGLOVE_SCENE_H_

#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>

#include "core/geometry/pose2.h"
#include "core/graph/pose_graph.h"
#include "core/map/occupancy_grid.h"

namespace vlpg::server::foxglove {

// The VLPG's nodes as one foxglove.SceneUpdate entity "vlpg_nodes" in the map frame: an arrow
// per node along its heading. Nodes in 'probability' (the current query's top k, node id ->
// p(object) of paper eq. 3) are coloured blue (0) to red (1); the others are grey. 'object'
// names the query ("" before the first mission); it goes into the entity's metadata.
nlohmann::json nodes_scene(std::span<const Node> nodes,
                           const std::unordered_map<NodeId, double>& probability,
                           const std::string& object, double stamp_s);

struct ViewpointSceneOptions {
  double hfov_rad = 1.5707963267948966;  // The camera's horizontal FOV, rad (90 deg, as every FOV).
  double range_m = 4.0;                  // The FOV's range, m (serve's fov_range_m).
  int rays = 24;                         // Rays of the FOV fan, >= 2.
};

// The chosen viewpoint 'goal' as foxglove.SceneUpdate entity "viewpoint": an arrow and its FOV
// sector as a translucent fan, each ray stopped at the first occupied cell of 'map' when one
// is given. Without a goal the update deletes the entity.
nlohmann::json viewpoint_scene(const std::optional<Pose2>& goal, const OccupancyGrid* map,
                               const ViewpointSceneOptions& options, double stamp_s);

}  // namespace vlpg::server::foxglove

#endif  // VLPG_SERVER_FOXGLOVE_FOXGLOVE_SCENE_H_
