#include "server/cli/eval_output.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <utility>

#include "core/eval/eval_labels.h"
#include "core/eval/eval_tables.h"

namespace vlpg::server {
namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& field, const std::string& message) {
  throw EvalFileError({}, 0, field, message);
}

json pose_json(const Pose2& p) { return json::array({p.x, p.y, p.theta}); }

json poses_json(const std::vector<Pose2>& poses, int stride) {
  json out = json::array();
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const bool last = i + 1 == poses.size();
    if (i % static_cast<std::size_t>(stride) == 0 || last) out.push_back(pose_json(poses[i]));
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
          {"origin", pose_json(m.origin)},
          {"p_l", std::move(p_l)}};
}

// Reads the fields of one JSON object, remembering which were read so the rest can be rejected.
class FieldReader {
 public:
  FieldReader(const json& object, std::string at) : object_(object), at_(std::move(at)) {
    if (!object_.is_object()) fail(at_.empty() ? "(line)" : at_, "must be a JSON object");
  }
  const json& member(const std::string& key) {
    if (!object_.contains(key)) fail(at_ + key, "is missing");
    read_.insert(key);
    return object_.at(key);
  }
  double number(const std::string& key) {
    const json& v = member(key);
    if (!v.is_number() || !std::isfinite(v.get<double>()))
      fail(at_ + key, "must be a finite number");
    return v.get<double>();
  }
  std::optional<double> optional_number(const std::string& key) {
    if (member(key).is_null()) return std::nullopt;
    return number(key);
  }
  int integer(const std::string& key) {
    const json& v = member(key);
    if (!v.is_number_integer()) fail(at_ + key, "must be an integer");
    return v.get<int>();
  }
  std::uint64_t unsigned_integer(const std::string& key) {
    const json& v = member(key);
    if (!v.is_number_unsigned()) fail(at_ + key, "must be a non-negative integer");
    return v.get<std::uint64_t>();
  }
  bool boolean(const std::string& key) {
    const json& v = member(key);
    if (!v.is_boolean()) fail(at_ + key, "must be true or false");
    return v.get<bool>();
  }
  std::string string(const std::string& key) {
    const json& v = member(key);
    if (!v.is_string()) fail(at_ + key, "must be a string");
    return v.get<std::string>();
  }
  Pose2 pose(const json& v, const std::string& field) const {
    if (!v.is_array() || v.size() != 3 ||
        !std::all_of(v.begin(), v.end(), [](const json& x) { return x.is_number(); })) {
      fail(at_ + field, "must be an [x, y, theta] number triple");
    }
    return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
  }
  Pose2 pose(const std::string& key) { return pose(member(key), key); }
  std::vector<Pose2> poses(const std::string& key) {
    const json& v = member(key);
    if (!v.is_array()) fail(at_ + key, "must be an array of [x, y, theta]");
    std::vector<Pose2> out;
    for (std::size_t i = 0; i < v.size(); ++i) {
      out.push_back(pose(v[i], key + "[" + std::to_string(i) + "]"));
    }
    return out;
  }
  void reject_unknown() const {
    for (const auto& item : object_.items()) {
      if (!read_.contains(item.key())) fail(at_ + item.key(), "is not a known field");
    }
  }

 private:
  const json& object_;
  std::string at_;
  std::set<std::string> read_;
};

ProbabilityMapSnapshot probability_map_from_json(const json& v) {
  FieldReader r(v, "probability_map.");
  ProbabilityMapSnapshot m;
  m.width = r.integer("width");
  m.height = r.integer("height");
  m.resolution_m = r.number("resolution_m");
  m.origin = r.pose("origin");
  const json& p = r.member("p_l");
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

}  // namespace

EvalFileError::EvalFileError(std::filesystem::path file, int line, std::string field,
                             const std::string& message)
    : std::runtime_error((file.empty() ? std::string() : file.string() + ":") +
                         (line > 0 ? std::to_string(line) + ": " : std::string()) + field + " " +
                         message),
      file_(std::move(file)),
      line_(line),
      field_(std::move(field)),
      message_(message) {}

void EpisodeJsonOptions::validate() const {
  if (trajectory_stride < 1) {
    throw std::invalid_argument("EpisodeJsonOptions.trajectory_stride must be >= 1, got " +
                                std::to_string(trajectory_stride));
  }
  if (probability_decimals < -1 || probability_decimals > 9) {
    throw std::invalid_argument("EpisodeJsonOptions.probability_decimals must be in [-1, 9], got " +
                                std::to_string(probability_decimals));
  }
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
            {"angular_error_deg", r.angular_error_deg},
            {"sae_term", r.sae_term},
            {"path_length_m", r.path_length_m},
            {"sim_time_s", r.sim_time_s},
            {"wall_time_s", r.wall_time_s},
            {"replans", r.replans},
            {"clusters_tried", r.clusters_tried},
            {"start", pose_json(r.start)},
            {"final_pose", pose_json(r.final_pose)},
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
  FieldReader f(object, "");
  EpisodeRecord r;
  r.world = f.string("world");
  r.method = f.string("method");
  r.object = f.string("object");
  r.perturbation = f.string("perturbation");
  r.seed = f.unsigned_integer("seed");
  r.success = f.boolean("success");
  r.outcome = f.string("outcome");
  r.pixel_error_px = f.optional_number("pixel_error_px");
  r.angular_error_deg = f.number("angular_error_deg");
  r.sae_term = f.number("sae_term");
  r.path_length_m = f.number("path_length_m");
  r.sim_time_s = f.number("sim_time_s");
  r.wall_time_s = f.number("wall_time_s");
  r.replans = f.integer("replans");
  r.clusters_tried = f.integer("clusters_tried");
  r.start = f.pose("start");
  r.final_pose = f.pose("final_pose");
  r.trajectory = f.poses("trajectory");
  r.viewpoints = f.poses("viewpoints");
  r.objects = f.poses("objects");
  const json& map = f.member("probability_map");
  if (!map.is_null()) r.probability_map = probability_map_from_json(map);
  f.reject_unknown();
  return r;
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
    } catch (const json::parse_error& e) {
      throw EvalFileError(path, number, "(line)", std::string("is not valid JSON: ") + e.what());
    } catch (const EvalFileError& e) {
      throw EvalFileError(path, number, e.field(), e.message());
    }
  }
  return records;
}

namespace {

std::string file_stem(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const bool keep = std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '-';
    out += keep ? c : '_';
  }
  return out;
}

std::string joined(const std::vector<std::string>& items, const std::string& separator) {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : separator) + item;
  return out;
}

std::string report_header(const std::vector<EpisodeRecord>& records,
                          const EvalReportOptions& options) {
  std::set<std::string> worlds;
  std::set<std::uint64_t> seeds;
  for (const EpisodeRecord& r : records) {
    worlds.insert(r.world);
    seeds.insert(r.seed);
  }
  std::vector<std::string> methods;
  for (const std::string& m : ordered_methods(records)) {
    methods.push_back(method_display_name(m) + " (`" + m + "`)");
  }
  std::vector<std::string> seed_list;
  for (const std::uint64_t s : seeds) seed_list.push_back(std::to_string(s));
  std::ostringstream out;
  out << "# VLPG-Nav evaluation\n\n"
      << "- World: " << joined({worlds.begin(), worlds.end()}, ", ") << "\n"
      << "- Methods: " << joined(methods, ", ") << "\n"
      << "- Objects: " << joined(ordered_objects(records), ", ") << "\n"
      << "- Perturbations: " << joined(ordered_perturbations(records), ", ") << "\n"
      << "- Seeds: " << seeds.size() << " (" << joined(seed_list, ", ") << ")\n"
      << "- Episodes: " << records.size() << "\n\n";
  if (!options.commands.empty()) out << "```\n" << joined(options.commands, "\n") << "\n```\n\n";
  out << "SAE is paper eq. 8 with dtheta_max = 90 deg; success means an instance of the object is "
         "in the camera FOV, unoccluded and within range at the true end pose. Intervals are "
         "95% Student-t over seeds (each seed's episodes aggregated first); none with one "
         "seed.\n\n";
  return out.str();
}

std::string report_markdown(const std::vector<EpisodeRecord>& records,
                            const EvalReportOptions& options,
                            const std::vector<std::string>& grid_figures) {
  std::string md = report_header(records, options);
  md += "## Summary per method\n\n" + summary_table(records) + "\n";
  md +=
      "## Table I: pixel error of the bounding box centre (px)\n\n"
      "Mean |bbox centre column - W/2| over the episodes with a detection at the end pose; "
      "\"-\" where the object was never detected.\n\n" +
      pixel_error_table(records) + "\n";
  md +=
      "## Table II: angular error (deg) and SAE\n\n"
      "Mean angle between the heading and the line of sight to the object's centre over the "
      "successful episodes; \"-\" where none succeeded. Last row: SAE per method.\n\n" +
      angular_error_table(records) + "\n";
  md += "## SAE per perturbation\n\n" + perturbation_table(records) + "\n";
  md += "## Figures\n\n";
  for (const std::string& f : grid_figures) md += "![" + f + "](" + f + ")\n\n";
  return md;
}

// Per object the episode drawn in a method's grid: nominal first, then the lowest seed.
std::vector<EpisodeRecord> grid_episodes(const std::vector<EpisodeRecord>& records,
                                         const std::string& method, int max_tiles) {
  std::vector<EpisodeRecord> tiles;
  for (const std::string& object : ordered_objects(records)) {
    const EpisodeRecord* best = nullptr;
    for (const EpisodeRecord& r : records) {
      if (r.method != method || r.object != object) continue;
      const auto key = [](const EpisodeRecord& e) {
        return std::pair(e.perturbation != "nominal", e.seed);
      };
      if (best == nullptr || key(r) < key(*best)) best = &r;
    }
    if (best != nullptr && static_cast<int>(tiles.size()) < max_tiles) tiles.push_back(*best);
  }
  return tiles;
}

// Up to 'max' episodes, round-robin over methods, each method's failures before its successes.
std::vector<const EpisodeRecord*> single_episodes(const std::vector<EpisodeRecord>& records,
                                                  int max) {
  std::vector<std::vector<const EpisodeRecord*>> queues;
  for (const std::string& m : ordered_methods(records)) {
    std::vector<const EpisodeRecord*> q;
    for (const bool success : {false, true}) {
      for (const EpisodeRecord& r : records) {
        if (r.method == m && r.success == success) q.push_back(&r);
      }
    }
    queues.push_back(q);
  }
  std::vector<const EpisodeRecord*> out;
  for (std::size_t k = 0; static_cast<int>(out.size()) < max; ++k) {
    bool any = false;
    for (const auto& q : queues) {
      if (k >= q.size() || static_cast<int>(out.size()) >= max) continue;
      out.push_back(q[k]);
      any = true;
    }
    if (!any) break;
  }
  return out;
}

void write_png(const std::filesystem::path& path, const cv::Mat& image) {
  bool ok = false;
  try {
    ok = cv::imwrite(path.string(), image);
  } catch (const cv::Exception& e) {
    throw EvalFileError(path, 0, "(file)", std::string("could not be written: ") + e.what());
  }
  if (!ok) throw EvalFileError(path, 0, "(file)", "could not be written");
}

}  // namespace

EvalReportFiles write_eval_report(const std::vector<EpisodeRecord>& records, const World& world,
                                  const std::filesystem::path& out_dir,
                                  const EvalReportOptions& options) {
  if (records.empty()) throw std::invalid_argument("write_eval_report: no episode records");
  if (options.max_grid_tiles < 1 || options.max_episode_figures < 0) {
    throw std::invalid_argument(
        "EvalReportOptions: max_grid_tiles must be >= 1 and "
        "max_episode_figures >= 0");
  }
  options.grid.validate();
  std::error_code ec;
  std::filesystem::create_directories(out_dir / "figures", ec);
  if (ec)
    throw EvalFileError(out_dir / "figures", 0, "(folder)", "cannot be created: " + ec.message());
  EvalReportFiles files;
  if (options.write_jsonl) {
    files.jsonl = out_dir / "episodes.jsonl";
    write_episodes_jsonl(records, files.jsonl, options.jsonl);
  }
  std::vector<std::string> grid_names;
  for (const std::string& method : ordered_methods(records)) {
    const std::string name = "figures/" + file_stem(method) + ".png";
    write_png(out_dir / name,
              draw_episode_grid(world, grid_episodes(records, method, options.max_grid_tiles),
                                method_display_name(method), options.grid));
    files.figures.push_back(out_dir / name);
    grid_names.push_back(name);
  }
  for (const EpisodeRecord* r : single_episodes(records, options.max_episode_figures)) {
    const std::filesystem::path path =
        out_dir / "figures" /
        (file_stem(r->method) + "_" + file_stem(r->object) + "_" + file_stem(r->perturbation) +
         "_" + std::to_string(r->seed) + ".png");
    write_png(path, draw_episode_figure(world, *r, options.grid.tile));
    files.figures.push_back(path);
  }
  files.report = out_dir / "report.md";
  std::ofstream out(files.report, std::ios::trunc);
  out << report_markdown(records, options, grid_names);
  out.flush();
  if (!out) throw EvalFileError(files.report, 0, "(file)", "could not be written");
  return files;
}

}  // namespace vlpg::server
