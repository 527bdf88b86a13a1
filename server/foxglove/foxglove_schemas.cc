#include "server/foxglove/foxglove_schemas.h"

#include <initializer_list>
#include <stdexcept>
#include <string>
#include <utility>

namespace vlpg::server::foxglove {
namespace {

using nlohmann::json;
using Fields = std::initializer_list<std::pair<const char*, json>>;

json number() { return {{"type", "number"}}; }
json boolean() { return {{"type", "boolean"}}; }
json string() { return {{"type", "string"}}; }
json bytes() { return {{"type", "string"}, {"contentEncoding", "base64"}}; }
json uint() { return {{"type", "integer"}, {"minimum", 0}}; }
json array(json items) { return {{"type", "array"}, {"items", std::move(items)}}; }

// An object schema titled 'title' whose every field in 'fields' is required.
json object(const char* title, Fields fields) {
  json properties = json::object();
  json required = json::array();
  for (const auto& [name, schema] : fields) {
    properties[name] = schema;
    required.push_back(name);
  }
  return {{"title", title},
          {"type", "object"},
          {"properties", std::move(properties)},
          {"required", std::move(required)}};
}

// A foxglove enum: oneOf the named constants 0, 1, 2, ...
json enumeration(const char* title, std::initializer_list<const char*> names) {
  json one_of = json::array();
  int value = 0;
  for (const char* name : names) one_of.push_back({{"title", name}, {"const", value++}});
  return {{"title", title}, {"oneOf", std::move(one_of)}};
}

// foxglove's time and duration: {sec, nsec}.
json time(const char* title) {
  return {
      {"type", "object"},
      {"title", title},
      {"properties",
       {{"sec", uint()}, {"nsec", {{"type", "integer"}, {"minimum", 0}, {"maximum", 999999999}}}}}};
}

json vector2() { return object("foxglove.Vector2", {{"x", number()}, {"y", number()}}); }
json vector3() {
  return object("foxglove.Vector3", {{"x", number()}, {"y", number()}, {"z", number()}});
}
json point2() { return object("foxglove.Point2", {{"x", number()}, {"y", number()}}); }
json point3() {
  return object("foxglove.Point3", {{"x", number()}, {"y", number()}, {"z", number()}});
}
json quaternion() {
  return object("foxglove.Quaternion",
                {{"x", number()}, {"y", number()}, {"z", number()}, {"w", number()}});
}
json pose() {
  return object("foxglove.Pose", {{"position", vector3()}, {"orientation", quaternion()}});
}
json color() {
  return object("foxglove.Color",
                {{"r", number()}, {"g", number()}, {"b", number()}, {"a", number()}});
}
json key_values() {
  return array(object("foxglove.KeyValuePair", {{"key", string()}, {"value", string()}}));
}

json grid() {
  const json field = object(
      "foxglove.PackedElementField",
      {{"name", string()},
       {"offset", uint()},
       {"type", enumeration("foxglove.NumericType", {"UNKNOWN", "UINT8", "INT8", "UINT16", "INT16",
                                                     "UINT32", "INT32", "FLOAT32", "FLOAT64"})}});
  return object("foxglove.Grid", {{"timestamp", time("time")},
                                  {"frame_id", string()},
                                  {"pose", pose()},
                                  {"column_count", uint()},
                                  {"cell_size", vector2()},
                                  {"row_stride", uint()},
                                  {"cell_stride", uint()},
                                  {"fields", array(field)},
                                  {"data", bytes()}});
}

json scene_entity() {
  const json arrow = object("foxglove.ArrowPrimitive", {{"pose", pose()},
                                                        {"shaft_length", number()},
                                                        {"shaft_diameter", number()},
                                                        {"head_length", number()},
                                                        {"head_diameter", number()},
                                                        {"color", color()}});
  const json cube =
      object("foxglove.CubePrimitive", {{"pose", pose()}, {"size", vector3()}, {"color", color()}});
  const json sphere = object("foxglove.SpherePrimitive",
                             {{"pose", pose()}, {"size", vector3()}, {"color", color()}});
  const json cylinder = object("foxglove.CylinderPrimitive", {{"pose", pose()},
                                                              {"size", vector3()},
                                                              {"bottom_scale", number()},
                                                              {"top_scale", number()},
                                                              {"color", color()}});
  const json line =
      object("foxglove.LinePrimitive",
             {{"type", enumeration("foxglove.LineType", {"LINE_STRIP", "LINE_LOOP", "LINE_LIST"})},
              {"pose", pose()},
              {"thickness", number()},
              {"scale_invariant", boolean()},
              {"points", array(point3())},
              {"color", color()},
              {"colors", array(color())},
              {"indices", array(uint())}});
  const json triangles = object("foxglove.TriangleListPrimitive", {{"pose", pose()},
                                                                   {"points", array(point3())},
                                                                   {"color", color()},
                                                                   {"colors", array(color())},
                                                                   {"indices", array(uint())}});
  const json text = object("foxglove.TextPrimitive", {{"pose", pose()},
                                                      {"billboard", boolean()},
                                                      {"font_size", number()},
                                                      {"scale_invariant", boolean()},
                                                      {"color", color()},
                                                      {"text", string()}});
  const json model = object("foxglove.ModelPrimitive", {{"pose", pose()},
                                                        {"scale", vector3()},
                                                        {"color", color()},
                                                        {"override_color", boolean()},
                                                        {"url", string()},
                                                        {"media_type", string()},
                                                        {"data", bytes()}});
  return object("foxglove.SceneEntity", {{"timestamp", time("time")},
                                         {"frame_id", string()},
                                         {"id", string()},
                                         {"lifetime", time("duration")},
                                         {"frame_locked", boolean()},
                                         {"metadata", key_values()},
                                         {"arrows", array(arrow)},
                                         {"cubes", array(cube)},
                                         {"spheres", array(sphere)},
                                         {"cylinders", array(cylinder)},
                                         {"lines", array(line)},
                                         {"triangles", array(triangles)},
                                         {"texts", array(text)},
                                         {"models", array(model)}});
}

json scene_update() {
  const json deletion =
      object("foxglove.SceneEntityDeletion",
             {{"timestamp", time("time")},
              {"type", enumeration("foxglove.SceneEntityDeletionType", {"MATCHING_ID", "ALL"})},
              {"id", string()}});
  return object("foxglove.SceneUpdate",
                {{"deletions", array(deletion)}, {"entities", array(scene_entity())}});
}

json image_annotations() {
  const json circle = object("foxglove.CircleAnnotation", {{"timestamp", time("time")},
                                                           {"position", point2()},
                                                           {"diameter", number()},
                                                           {"thickness", number()},
                                                           {"fill_color", color()},
                                                           {"outline_color", color()}});
  const json points =
      object("foxglove.PointsAnnotation",
             {{"timestamp", time("time")},
              {"type", enumeration("foxglove.PointsAnnotationType",
                                   {"UNKNOWN", "POINTS", "LINE_LOOP", "LINE_STRIP", "LINE_LIST"})},
              {"points", array(point2())},
              {"outline_color", color()},
              {"outline_colors", array(color())},
              {"fill_color", color()},
              {"thickness", number()}});
  const json text = object("foxglove.TextAnnotation", {{"timestamp", time("time")},
                                                       {"position", point2()},
                                                       {"text", string()},
                                                       {"font_size", number()},
                                                       {"text_color", color()},
                                                       {"background_color", color()}});
  json schema =
      object("foxglove.ImageAnnotations",
             {{"circles", array(circle)}, {"points", array(points)}, {"texts", array(text)}});
  schema["properties"]["timestamp"] = time("time");  // Optional, as published.
  schema["properties"]["metadata"] = key_values();
  return schema;
}

json log() {
  return object("foxglove.Log",
                {{"timestamp", time("time")},
                 {"level", enumeration("foxglove.LogLevel",
                                       {"UNKNOWN", "DEBUG", "INFO", "WARNING", "ERROR", "FATAL"})},
                 {"message", string()},
                 {"name", string()},
                 {"file", string()},
                 {"line", uint()}});
}

// Ours: a mission event as stored and streamed (README "API": mission events), with the
// stream's seq and the whole payload in 'data'. Foxglove derives its message paths from the
// schema and takes one "type" per field, and "properties" for every object: so no nullable
// fields here ('goal' is left out when there is none) and 'data' declares the fields every
// event has (the others, e.g. 'result', are in the message all the same).
json mission_event() {
  json schema = object("vlpg.MissionEvent",
                       {{"timestamp", time("time")},
                        {"seq", uint()},
                        {"mission_id", uint()},
                        {"type", string()},
                        {"state", string()},
                        {"message", string()},
                        {"data", object("vlpg.MissionEventPayload", {{"type", string()},
                                                                     {"state", string()},
                                                                     {"stamp", number()},
                                                                     {"message", string()}})}});
  schema["properties"]["data"]["required"] = json::array();  // Not every event has them all.
  schema["properties"]["goal"] =
      object("vlpg.Pose2", {{"x", number()}, {"y", number()}, {"theta", number()}});
  schema["$comment"] = "vlpg-nav mission event; data: the event payload (README API)";
  return schema;
}

}  // namespace

json json_schema(std::string_view schema_name) {
  if (schema_name == "foxglove.Grid") return grid();
  if (schema_name == "foxglove.PoseInFrame") {
    return object("foxglove.PoseInFrame",
                  {{"timestamp", time("time")}, {"frame_id", string()}, {"pose", pose()}});
  }
  if (schema_name == "foxglove.PosesInFrame") {
    return object("foxglove.PosesInFrame",
                  {{"timestamp", time("time")}, {"frame_id", string()}, {"poses", array(pose())}});
  }
  if (schema_name == "foxglove.FrameTransform") {
    return object("foxglove.FrameTransform", {{"timestamp", time("time")},
                                              {"parent_frame_id", string()},
                                              {"child_frame_id", string()},
                                              {"translation", vector3()},
                                              {"rotation", quaternion()}});
  }
  if (schema_name == "foxglove.SceneUpdate") return scene_update();
  if (schema_name == "foxglove.CompressedImage") {
    return object("foxglove.CompressedImage", {{"timestamp", time("time")},
                                               {"frame_id", string()},
                                               {"data", bytes()},
                                               {"format", string()}});
  }
  if (schema_name == "foxglove.ImageAnnotations") return image_annotations();
  if (schema_name == "foxglove.Log") return log();
  if (schema_name == "vlpg.MissionEvent") return mission_event();
  throw std::invalid_argument("no JSON Schema for '" + std::string(schema_name) + "'");
}

}  // namespace vlpg::server::foxglove
