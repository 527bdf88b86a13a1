#include "server/foxglove/foxglove_messages.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>

#include "server/http/base64.h"

namespace vlpg::server::foxglove {
namespace {

using nlohmann::json;

// Millimetres and 1e-4 are finer than the maps (5 cm cells) and keep the JSON short.
double round_to(double v, double step) {
  return std::isfinite(v) ? std::round(v / step) * step : 0.0;
}
double mm(double v) { return round_to(v, 1e-3); }

double number(const json& object, const char* key) {
  const auto it = object.find(key);
  return it != object.end() && it->is_number() ? it->get<double>() : 0.0;
}

std::string text(const json& object, const char* key) {
  const auto it = object.find(key);
  return it != object.end() && it->is_string() ? it->get<std::string>() : std::string();
}

json origin_pose(const json& origin) {
  const Pose2 o = parse_pose(origin).value_or(Pose2{});
  return foxglove_pose(o.x, o.y, 0.0, o.theta);
}

// A grid of one 'type' field (foxglove.NumericType) of one byte per cell.
json byte_grid(double stamp_s, json pose, int width, double resolution, const char* field, int type,
               std::string base64) {
  return {{"timestamp", foxglove_time(stamp_s)},
          {"frame_id", kMapFrame},
          {"pose", std::move(pose)},
          {"column_count", width},
          {"cell_size", {{"x", resolution}, {"y", resolution}}},
          {"row_stride", width},
          {"cell_stride", 1},
          {"fields", json::array({{{"name", field}, {"offset", 0}, {"type", type}}})},
          {"data", std::move(base64)}};
}

constexpr int kUint8 = 1;  // foxglove.NumericType.
constexpr int kInt8 = 2;

json point2(double x, double y) { return {{"x", x}, {"y", y}}; }

}  // namespace

json foxglove_time(double stamp_s) {
  const std::uint64_t ns = timestamp_ns(stamp_s);
  return {{"sec", ns / 1000000000u}, {"nsec", ns % 1000000000u}};
}

std::uint64_t timestamp_ns(double stamp_s) {
  if (!std::isfinite(stamp_s) || stamp_s <= 0.0) return 0;
  return static_cast<std::uint64_t>(std::llround(stamp_s * 1e9));
}

std::optional<Pose2> parse_pose(const json& pose) {
  if (!pose.is_object()) return std::nullopt;
  return Pose2{number(pose, "x"), number(pose, "y"), number(pose, "theta")};
}

json foxglove_pose(double x, double y, double z, double yaw) {
  return {{"position", {{"x", mm(x)}, {"y", mm(y)}, {"z", mm(z)}}},
          {"orientation",
           {{"x", 0.0},
            {"y", 0.0},
            {"z", round_to(std::sin(0.5 * yaw), 1e-4)},
            {"w", round_to(std::cos(0.5 * yaw), 1e-4)}}}};
}

json rgba(double r, double g, double b, double a) {
  return {{"r", round_to(r, 1e-3)}, {"g", round_to(g, 1e-3)}, {"b", round_to(b, 1e-3)}, {"a", a}};
}

json occupancy_grid(const OccupancyGrid& map, double stamp_s) {
  const std::vector<std::int8_t>& cells = map.data();
  const Pose2& o = map.origin();
  return byte_grid(stamp_s, foxglove_pose(o.x, o.y, 0.0, o.theta), map.width(), map.resolution(),
                   "occupancy", kInt8,
                   http::base64_encode(std::string_view(reinterpret_cast<const char*>(cells.data()),
                                                        cells.size())));
}

json probability_grid(const json& probability_map, double stamp_s) {
  const auto width = static_cast<int>(number(probability_map, "width"));
  return byte_grid(stamp_s, origin_pose(probability_map.value("origin", json())), width,
                   number(probability_map, "resolution"), "p_l", kUint8,
                   text(probability_map, "p_l"));
}

json pose_in_frame(const Pose2& pose, double stamp_s) {
  return {{"timestamp", foxglove_time(stamp_s)},
          {"frame_id", kMapFrame},
          {"pose", foxglove_pose(pose.x, pose.y, 0.0, pose.theta)}};
}

json poses_in_frame(std::span<const Pose2> poses, double stamp_s) {
  json list = json::array();
  for (const Pose2& p : poses) list.push_back(foxglove_pose(p.x, p.y, 0.0, p.theta));
  return {{"timestamp", foxglove_time(stamp_s)}, {"frame_id", kMapFrame}, {"poses", list}};
}

json frame_transform(const Pose2& pose, double stamp_s) {
  const json p = foxglove_pose(pose.x, pose.y, 0.0, pose.theta);
  return {{"timestamp", foxglove_time(stamp_s)},
          {"parent_frame_id", kMapFrame},
          {"child_frame_id", kRobotFrame},
          {"translation", p["position"]},
          {"rotation", p["orientation"]}};
}

json compressed_image(const json& frame) {
  return {{"timestamp", foxglove_time(number(frame, "stamp"))},
          {"frame_id", kCameraFrame},
          {"data", text(frame, "jpeg")},
          {"format", "jpeg"}};
}

json image_annotations(const json& frame) {
  const json time = foxglove_time(number(frame, "stamp"));
  json out = {{"timestamp", time},
              {"circles", json::array()},
              {"points", json::array()},
              {"texts", json::array()}};
  const auto d = frame.find("detection");
  if (d == frame.end() || !d->is_object()) return out;
  // Pixel edges: the box covers columns u_min..u_max inclusive.
  const double u0 = number(*d, "u_min"), v0 = number(*d, "v_min");
  const double u1 = number(*d, "u_max") + 1.0, v1 = number(*d, "v_max") + 1.0;
  const json green = rgba(0.1, 0.9, 0.2, 1.0);
  constexpr int kLineLoop = 2;  // foxglove.PointsAnnotationType.
  out["points"].push_back(
      {{"timestamp", time},
       {"type", kLineLoop},
       {"points", json::array({point2(u0, v0), point2(u1, v0), point2(u1, v1), point2(u0, v1)})},
       {"outline_color", green},
       {"outline_colors", json::array()},
       {"fill_color", rgba(0.0, 0.0, 0.0, 0.0)},
       {"thickness", 2.0}});
  char score[16];
  std::snprintf(score, sizeof(score), "%.2f", number(*d, "score"));
  out["texts"].push_back({{"timestamp", time},
                          {"position", point2(u0, std::max(0.0, v0 - 14.0))},
                          {"text", text(*d, "label") + " " + score},
                          {"font_size", 12.0},
                          {"text_color", rgba(1.0, 1.0, 1.0, 1.0)},
                          {"background_color", rgba(0.1, 0.6, 0.2, 0.8)}});
  return out;
}

json mission_event(std::uint64_t seq, const json& event) {
  json out = {{"timestamp", foxglove_time(number(event, "stamp"))},
              {"seq", seq},
              {"mission_id", static_cast<std::int64_t>(number(event, "mission_id"))},
              {"type", text(event, "type")},
              {"state", text(event, "state")},
              {"message", text(event, "message")},
              {"data", event.is_object() ? event : json::object()}};
  if (const std::optional<Pose2> goal = parse_pose(event.value("goal", json()))) {
    out["goal"] = {{"x", goal->x}, {"y", goal->y}, {"theta", goal->theta}};
  }
  return out;
}

json mission_log(const json& event) {
  const std::string type = text(event, "type");
  constexpr int kInfo = 2, kWarning = 3, kError = 4;  // foxglove.LogLevel.
  int level = kInfo;
  if (type == "aborted") level = kError;
  if (type == "stuck" || type == "unreachable" || type == "canceled") level = kWarning;
  const auto id = event.find("mission_id");
  const std::string name =
      id != event.end() && id->is_number_integer() ? "mission " + id->dump() : "mission";
  return {{"timestamp", foxglove_time(number(event, "stamp"))},
          {"level", level},
          {"message", type + ": " + text(event, "message")},
          {"name", name},
          {"file", ""},
          {"line", 0}};
}

}  // namespace vlpg::server::foxglove
