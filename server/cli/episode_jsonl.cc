#include "server/cli/episode_jsonl.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <string>
#include <utility>

#include "core/options/option_checks.h"
#include "server/json/strict_object.h"

namespace vlpg::server {
namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& field, const std::string& message) {
  throw EvalFileError({}, 0, field, message);
}

// Poses are stored as [x, y, theta]: a trajectory has thousands.
json pose_array_json(const Pose2& p) { return json::array({p.x, p.y, p.theta}); }

json poses_json(const std::vector<Pose2>& poses, int stride) {
  json out = json::array();
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const bool last = i + 1 == poses.size();
    if (i % static_cast<std::size_t>(stride) == 0 || last) out.push_back(pose_array_json(poses[i]));
  }
  return out;
}

json probability_map_json(const ProbabilityMapSnapshot& m, int decimals) {
  json p_l = json::array();
  const double scale = decimals >= 0 ? std::pow(10.0, decimals) : 0.0;
  for (const float p : m.p_l) {
    p_l.push_back(decimals >= 0 ? json(std::round(static_cast<double>(p) * scale) / scale)
                                : json(p));
  }
  return {{"width", m.width},
          {"height", m.height},
          {"resolution_m", m.resolution_m},
          {"origin", pose_array_json(m.origin)},
          {"p_l", std::move(p_l)}};
}

Pose2 pose_at(const json& v, const std::string& path) {
  if (!v.is_array() || v.size() != 3 ||
      !std::all_of(v.begin(), v.end(), [](const json& x) { return x.is_number(); })) {
    throw JsonFieldError(JsonFault::kWrongType, path, "", "an [x, y, theta] number triple",
                         v.type_name());
  }
  return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
}

Pose2 pose(StrictObject& object, const char* key) {
  return pose_at(object.required(key), object.path_of(key));
}

std::vector<Pose2> poses(StrictObject& object, const char* key) {
  const json& v = object.required(key);
  if (!v.is_array()) {
    throw JsonFieldError(JsonFault::kWrongType, object.path_of(key), key,
                         "an array of [x, y, theta]", v.type_name());
  }
  std::vector<Pose2> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    out.push_back(pose_at(v[i], json_element_path(object.path_of(key), i)));
  }
  return out;
}

std::optional<double> optional_number(StrictObject& object, const char* key) {
  if (object.required(key).is_null()) return std::nullopt;
  return object.number(key);
}

ProbabilityMapSnapshot probability_map_from_json(const json& v) {
  StrictObject r(v, "probability_map");
  ProbabilityMapSnapshot m;
  m.width = r.integer("width");
  m.height = r.integer("height");
  m.resolution_m = r.number("resolution_m");
  m.origin = pose(r, "origin");
  const json& p = r.required("p_l");
  if (m.width < 0 || m.height < 0 || !p.is_array() ||
      p.size() != static_cast<std::size_t>(m.width) * static_cast<std::size_t>(m.height)) {
    fail("probability_map.p_l", "must be an array of width * height numbers");
  }
  for (const json& x : p) {
    if (!x.is_number()) fail("probability_map.p_l", "must hold numbers only");
    m.p_l.push_back(x.get<float>());
  }
  r.reject_unknown();
  return m;
}

EpisodeRecord read_episode(const json& object) {
  StrictObject f(object, "");
  EpisodeRecord r;
  r.world = f.string("world");
  r.method = f.string("method");
  r.object = f.string("object");
  r.perturbation = f.string("perturbation");
  r.seed = f.unsigned_integer("seed");
  r.success = f.boolean("success");
  r.outcome = f.string("outcome");
  r.pixel_error_px = optional_number(f, "pixel_error_px");
  // Null where nothing ended in view; the record keeps its default (180 deg) there.
  if (const std::optional<double> angle = optional_number(f, "angular_error_deg")) {
    r.angular_error_deg = *angle;
  }
  r.sae_term = f.number("sae_term");
  r.path_length_m = f.number("path_length_m");
  r.sim_time_s = f.number("sim_time_s");
  r.wall_time_s = f.number("wall_time_s");
  r.replans = f.integer("replans");
  r.clusters_tried = f.integer("clusters_tried");
  r.start = pose(f, "start");
  r.final_pose = pose(f, "final_pose");
  r.trajectory = poses(f, "trajectory");
  r.viewpoints = poses(f, "viewpoints");
  r.objects = poses(f, "objects");
  const json& map = f.required("probability_map");
  if (!map.is_null()) r.probability_map = probability_map_from_json(map);
  f.reject_unknown();
  return r;
}

}  // namespace

void EpisodeJsonOptions::validate() const {
  const OptionChecks checks("EpisodeJsonOptions");
  checks.require(trajectory_stride >= 1, "trajectory_stride", trajectory_stride, ">= 1");
  checks.require(probability_decimals >= -1 && probability_decimals <= 9, "probability_decimals",
                 probability_decimals, "in [-1, 9]");
}

json episode_to_json(const EpisodeRecord& r, const EpisodeJsonOptions& options) {
  options.validate();
  json j = {{"world", r.world},
            {"method", r.method},
            {"object", r.object},
            {"perturbation", r.perturbation},
            {"seed", r.seed},
            {"success", r.success},
            {"outcome", r.outcome},
            {"pixel_error_px", r.pixel_error_px ? json(*r.pixel_error_px) : json(nullptr)},
            // An angle to an object not in view measures nothing: null, as in mission results.
            {"angular_error_deg", r.success ? json(r.angular_error_deg) : json(nullptr)},
            {"sae_term", r.sae_term},
            {"path_length_m", r.path_length_m},
            {"sim_time_s", r.sim_time_s},
            {"wall_time_s", r.wall_time_s},
            {"replans", r.replans},
            {"clusters_tried", r.clusters_tried},
            {"start", pose_array_json(r.start)},
            {"final_pose", pose_array_json(r.final_pose)},
            {"trajectory", poses_json(r.trajectory, options.trajectory_stride)},
            {"viewpoints", poses_json(r.viewpoints, 1)},
            {"objects", poses_json(r.objects, 1)}};
  j["probability_map"] =
      r.probability_map && options.include_probability_map
          ? probability_map_json(*r.probability_map, options.probability_decimals)
          : json(nullptr);
  return j;
}

EpisodeRecord episode_from_json(const json& object) {
  try {
    return read_episode(object);
  } catch (const JsonFieldError& e) {
    // The line itself is named "(line)", as the file reader names a line that is not JSON.
    throw EvalFileError({}, 0, e.path().empty() ? "(line)" : e.path(), e.description());
  }
}

void write_episodes_jsonl(const std::vector<EpisodeRecord>& records,
                          const std::filesystem::path& path, const EpisodeJsonOptions& options) {
  std::ofstream out(path, std::ios::trunc);
  if (!out) throw EvalFileError(path, 0, "(file)", "cannot be opened for writing");
  for (const EpisodeRecord& r : records) out << episode_to_json(r, options).dump() << '\n';
  out.flush();
  if (!out) throw EvalFileError(path, 0, "(file)", "could not be written");
}

std::vector<EpisodeRecord> read_episodes_jsonl(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw EvalFileError(path, 0, "(file)", "cannot be opened");
  std::vector<EpisodeRecord> records;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      records.push_back(episode_from_json(json::parse(line)));
    } catch (const json::exception& e) {
      throw EvalFileError(path, number, "(line)", std::string("is not valid JSON: ") + e.what());
    } catch (const EvalFileError& e) {
      throw EvalFileError(path, number, e.field(), e.message());
    }
  }
  return records;
}

}  // namespace vlpg::server
