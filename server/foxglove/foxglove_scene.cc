#include "server/foxglove/foxglove_scene.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/planning/centering/bbox_depth.h"
#include "server/foxglove/foxglove_messages.h"

namespace vlpg::server::foxglove {
namespace {

using nlohmann::json;

constexpr double kNodeArrowLength_m = 0.3;
constexpr double kViewpointArrowLength_m = 0.6;
constexpr double kSceneZ_m = 0.05;  // Above the grids, so the arrows are not hidden.

// An entity with every primitive list present (all are required by the published schema).
json entity(const char* id, double stamp_s, json metadata) {
  return {{"timestamp", foxglove_time(stamp_s)},
          {"frame_id", kMapFrame},
          {"id", id},
          {"lifetime", {{"sec", 0}, {"nsec", 0}}},
          {"frame_locked", false},
          {"metadata", std::move(metadata)},
          {"arrows", json::array()},
          {"cubes", json::array()},
          {"spheres", json::array()},
          {"cylinders", json::array()},
          {"lines", json::array()},
          {"triangles", json::array()},
          {"texts", json::array()},
          {"models", json::array()}};
}

// Millimetres: 0.7 * 0.3 would print as 0.21000000000000002 on every node.
double mm(double v) { return std::round(v * 1000.0) / 1000.0; }

json arrow(const Pose2& p, double length, json color) {
  return {{"pose", foxglove_pose(p.x, p.y, kSceneZ_m, p.theta)},
          {"shaft_length", mm(0.7 * length)},
          {"shaft_diameter", mm(0.12 * length)},
          {"head_length", mm(0.3 * length)},
          {"head_diameter", mm(0.3 * length)},
          {"color", std::move(color)}};
}

// Blue -> cyan -> yellow -> red over p in [0, 1].
json score_color(double p) {
  p = std::clamp(p, 0.0, 1.0);
  const double r = std::clamp(2.0 * p - 0.5, 0.0, 1.0);
  const double g = 1.0 - std::abs(2.0 * p - 1.0);
  const double b = std::clamp(1.0 - 2.0 * p, 0.0, 1.0);
  return rgba(r, g, b, 1.0);
}

json point3(double x, double y) { return {{"x", x}, {"y", y}, {"z", kSceneZ_m}}; }

json identity_pose() { return foxglove_pose(0.0, 0.0, 0.0, 0.0); }

// The end points of the FOV's rays from 'goal', left to right.
std::vector<std::pair<double, double>> fov_fan(const Pose2& goal, const OccupancyGrid* map,
                                               const ViewpointSceneOptions& options) {
  BboxDepthOptions ray;
  ray.max_range_m = options.range_m;
  const int rays = std::max(2, options.rays);
  std::vector<std::pair<double, double>> ends;
  for (int i = 0; i < rays; ++i) {
    const double heading =
        goal.theta + options.hfov_rad * (0.5 - static_cast<double>(i) / (rays - 1));
    double range = options.range_m;
    if (map) {
      range = raycast_range(*map, {goal.x, goal.y}, heading, ray).value_or(options.range_m);
    }
    ends.emplace_back(goal.x + range * std::cos(heading), goal.y + range * std::sin(heading));
  }
  return ends;
}

}  // namespace

json nodes_scene(std::span<const Node> nodes, const std::unordered_map<NodeId, double>& probability,
                 const std::string& object, double stamp_s) {
  json metadata = json::array({{{"key", "query"}, {"value", object}},
                               {{"key", "nodes"}, {"value", std::to_string(nodes.size())}},
                               {{"key", "scored"}, {"value", std::to_string(probability.size())}}});
  json e = entity("vlpg_nodes", stamp_s, std::move(metadata));
  json& arrows = e["arrows"];
  const json grey = rgba(0.6, 0.6, 0.6, 0.7);
  for (const Node& n : nodes) {
    const auto it = probability.find(n.id);
    arrows.push_back(arrow(n.pose, kNodeArrowLength_m,
                           it == probability.end() ? grey : score_color(it->second)));
  }
  return {{"deletions", json::array()}, {"entities", json::array({std::move(e)})}};
}

json viewpoint_scene(const std::optional<Pose2>& goal, const OccupancyGrid* map,
                     const ViewpointSceneOptions& options, double stamp_s) {
  if (!goal) {
    constexpr int kMatchingId = 0;  // foxglove.SceneEntityDeletionType.
    return {{"deletions", json::array({{{"timestamp", foxglove_time(stamp_s)},
                                        {"type", kMatchingId},
                                        {"id", "viewpoint"}}})},
            {"entities", json::array()}};
  }
  json e = entity("viewpoint", stamp_s, json::array());
  e["arrows"].push_back(arrow(*goal, kViewpointArrowLength_m, rgba(1.0, 0.8, 0.0, 1.0)));
  const std::vector<std::pair<double, double>> ends = fov_fan(*goal, map, options);
  json fan = json::array();
  json outline = json::array({point3(goal->x, goal->y)});
  for (std::size_t i = 0; i + 1 < ends.size(); ++i) {
    fan.push_back(point3(goal->x, goal->y));
    fan.push_back(point3(ends[i].first, ends[i].second));
    fan.push_back(point3(ends[i + 1].first, ends[i + 1].second));
  }
  for (const auto& [x, y] : ends) outline.push_back(point3(x, y));
  outline.push_back(point3(goal->x, goal->y));
  e["triangles"].push_back({{"pose", identity_pose()},
                            {"points", std::move(fan)},
                            {"color", rgba(1.0, 0.8, 0.0, 0.25)},
                            {"colors", json::array()},
                            {"indices", json::array()}});
  constexpr int kLineStrip = 0;  // foxglove.LineType.
  e["lines"].push_back({{"type", kLineStrip},
                        {"pose", identity_pose()},
                        {"thickness", 0.03},
                        {"scale_invariant", false},
                        {"points", std::move(outline)},
                        {"color", rgba(1.0, 0.8, 0.0, 0.9)},
                        {"colors", json::array()},
                        {"indices", json::array()}});
  return {{"deletions", json::array()}, {"entities", json::array({std::move(e)})}};
}

}  // namespace vlpg::server::foxglove
