#include "server/cli/dataset_score.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "core/options/option_checks.h"
#include "core/perception/query_prompt.h"

namespace vlpg::server {
namespace {

using Clock = std::chrono::steady_clock;

struct Box {
  double u_min, v_min, u_max, v_max;  // Inclusive pixel extent.
  double cu() const { return 0.5 * (u_min + u_max + 1.0); }
  double cv() const { return 0.5 * (v_min + v_max + 1.0); }
  double area() const { return (u_max - u_min + 1.0) * (v_max - v_min + 1.0); }
};

double iou(const Box& a, const Box& b) {
  const double w = std::min(a.u_max, b.u_max) - std::max(a.u_min, b.u_min) + 1.0;
  const double h = std::min(a.v_max, b.v_max) - std::max(a.v_min, b.v_min) + 1.0;
  if (w <= 0.0 || h <= 0.0) return 0.0;
  return w * h / (a.area() + b.area() - w * h);
}

std::vector<nlohmann::json> read_labels(const std::filesystem::path& folder) {
  std::ifstream in(folder / "labels.jsonl");
  if (!in)
    throw std::runtime_error("dataset score: cannot read " + (folder / "labels.jsonl").string());
  std::vector<nlohmann::json> labels;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) labels.push_back(nlohmann::json::parse(line));
  }
  return labels;
}

std::set<std::string> categories_of(const std::vector<nlohmann::json>& labels) {
  std::set<std::string> categories;
  for (const nlohmann::json& frame : labels) {
    for (const nlohmann::json& o : frame["objects"]) {
      if (!o["structural"].get<bool>()) categories.insert(o["category"].get<std::string>());
    }
  }
  return categories;
}

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// CPU time of the calling thread, s: on a loaded machine wall time measures the neighbours.
double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Running sums of the figures; finish() turns them into a DatasetScore.
struct Tally {
  int present = 0, present_hits = 0, absent = 0, absent_hits = 0, recalled = 0, false_pos = 0;
  int images = 0, detections = 0;
  double iou_sum = 0.0, image_s = 0.0, detect_s = 0.0, image_cpu_s = 0.0, detect_cpu_s = 0.0;
  std::vector<double> centre_errors;
};

// Scores one frame's detection of 'category' against its instances 'boxes' (empty: absent).
void score_detection(const std::optional<Detection>& d, const std::vector<Box>& boxes, Tally& t) {
  if (boxes.empty()) {
    t.false_pos += d ? 1 : 0;
    return;
  }
  if (!d) return;
  const Box found{double(d->u_min), double(d->v_min), double(d->u_max), double(d->v_max)};
  double best_iou = 0.0, best_error = INFINITY;
  bool inside = false;
  for (const Box& b : boxes) {
    best_iou = std::max(best_iou, iou(found, b));
    best_error = std::min(best_error, std::hypot(found.cu() - b.cu(), found.cv() - b.cv()));
    inside |= found.cu() >= b.u_min && found.cu() <= b.u_max + 1.0 && found.cv() >= b.v_min &&
              found.cv() <= b.v_max + 1.0;
  }
  t.recalled += inside ? 1 : 0;
  t.iou_sum += best_iou;
  t.centre_errors.push_back(best_error);
}

DatasetScore finish(const Tally& t, int frames, int categories) {
  DatasetScore s;
  s.frames = frames;
  s.categories = categories;
  s.present_cases = t.present;
  s.absent_cases = t.absent;
  const auto ratio = [](double a, double b) { return b > 0 ? a / b : 0.0; };
  s.p_present_above_0_9 = ratio(t.present_hits, t.present);
  s.p_absent_below_0_1 = ratio(t.absent_hits, t.absent);
  s.detection_recall = ratio(t.recalled, t.present);
  s.mean_iou = ratio(t.iou_sum, t.present);
  std::vector<double> errors = t.centre_errors;
  if (!errors.empty()) {
    std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
    s.median_centre_error_px = errors[errors.size() / 2];
  }
  s.false_positives_per_frame = ratio(t.false_pos, frames);
  s.encode_image_ms = 1e3 * ratio(t.image_s, t.images);
  s.detect_ms = 1e3 * ratio(t.detect_s, t.detections);
  s.encode_image_cpu_ms = 1e3 * ratio(t.image_cpu_s, t.images);
  s.detect_cpu_ms = 1e3 * ratio(t.detect_cpu_s, t.detections);
  return s;
}

}  // namespace

void DatasetScoreOptions::validate() const {
  const OptionChecks checks("DatasetScoreOptions");
  if (frames.empty()) checks.fail("frames", "is required");
  if (split != "test" && split != "train" && split != "all") {
    checks.fail("split", "'" + split + "' is not test, train or all");
  }
  checks.require(max_frames >= 1, "max_frames", max_frames, ">= 1");
  checks.probability(present_share, "present_share");
  checks.positive(logit_scale, "logit_scale");
  perception.validate();
}

DatasetScore score_dataset(const DatasetScoreOptions& o, std::ostream& progress) {
  o.validate();
  PerceptionOptions clip = o.perception;
  clip.kind = "clip";
  const Perception perception = make_perception(clip, {});
  const Encoder& encoder = *perception.encoder;
  const std::vector<nlohmann::json> labels = read_labels(o.frames);
  std::set<std::string> categories = categories_of(labels);
  if (!o.vocabulary_from.empty()) {
    const std::set<std::string> known = categories_of(read_labels(o.vocabulary_from));
    std::erase_if(categories, [&](const std::string& c) { return !known.contains(c); });
  }
  const std::vector<float> other = encoder.encode_text(other_prompt());
  std::map<std::string, std::vector<float>> prompts;
  for (const std::string& c : categories) prompts[c] = encoder.encode_text(object_prompt(c));

  Tally t;
  int frames = 0;
  for (const nlohmann::json& label : labels) {
    if (frames >= o.max_frames) break;
    if (o.split != "all" && label["split"].get<std::string>() != o.split) continue;
    const std::filesystem::path path = o.frames / label["frame"].get<std::string>();
    const cv::Mat frame = cv::imread(path.string(), cv::IMREAD_COLOR);
    if (frame.empty()) throw std::runtime_error("dataset score: cannot read " + path.string());
    ++frames;
    std::map<std::string, double> share;
    std::map<std::string, std::vector<Box>> boxes;
    for (const nlohmann::json& obj : label["objects"]) {
      const std::string c = obj["category"].get<std::string>();
      share[c] += obj["share"].get<double>();
      const auto& b = obj["box"];
      boxes[c].push_back(
          {b[0].get<double>(), b[1].get<double>(), b[2].get<double>(), b[3].get<double>()});
    }
    const Clock::time_point image_start = Clock::now();
    const double image_cpu = thread_cpu_s();
    const std::vector<float> image = encoder.encode_image(frame);
    t.image_cpu_s += thread_cpu_s() - image_cpu;
    t.image_s += seconds_since(image_start);
    ++t.images;
    for (const auto& [c, text] : prompts) {
      const double s = share.contains(c) ? share[c] : 0.0;
      if (s > 0.0 && s < o.present_share) continue;  // Small: neither present nor absent.
      double s_object = 0.0, s_other = 0.0;
      for (size_t i = 0; i < image.size(); ++i) {
        s_object += image[i] * text[i];
        s_other += image[i] * other[i];
      }
      const double p = 1.0 / (1.0 + std::exp(-o.logit_scale * (s_object - s_other)));
      (s > 0.0 ? t.present : t.absent) += 1;
      (s > 0.0 ? t.present_hits : t.absent_hits) += (s > 0.0 ? p > 0.9 : p < 0.1) ? 1 : 0;
      const Clock::time_point detect_start = Clock::now();
      const double detect_cpu = thread_cpu_s();
      const std::optional<Detection> d = perception.detector->detect(frame, c);
      t.detect_cpu_s += thread_cpu_s() - detect_cpu;
      t.detect_s += seconds_since(detect_start);
      ++t.detections;
      score_detection(d, s > 0.0 ? boxes[c] : std::vector<Box>{}, t);
    }
    if (frames % 20 == 0) progress << "\rscore: " << frames << " frames" << std::flush;
  }
  progress << "\rscore: " << frames << " frames, " << categories.size() << " categories\n";
  return finish(t, frames, static_cast<int>(categories.size()));
}

std::string format_dataset_score(const DatasetScore& s, const DatasetScoreOptions& o) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(3);
  out << "| figure | value |\n|---|---|\n"
      << "| frames (" << o.split << " split of " << o.frames.string() << ") | " << s.frames
      << " |\n| categories | " << s.categories << " |\n"
      << "| retrieval: p > 0.9 at >= " << std::setprecision(0) << o.present_share * 100
      << std::setprecision(3) << "% share (" << s.present_cases << " cases) | "
      << s.p_present_above_0_9 << " |\n"
      << "| retrieval: p < 0.1 when absent (" << s.absent_cases << " cases) | "
      << s.p_absent_below_0_1 << " |\n"
      << "| detection recall at >= " << std::setprecision(0) << o.present_share * 100
      << std::setprecision(3) << "% share | " << s.detection_recall << " |\n"
      << "| median box-centre error, px | " << s.median_centre_error_px << " |\n"
      << "| mean IoU (present cases) | " << s.mean_iou << " |\n"
      << "| false positives per frame (absent categories) | " << s.false_positives_per_frame
      << " |\n"
      << "| image embedding, ms per frame (" << o.perception.clip_threads
      << " thread): CPU / wall | " << s.encode_image_cpu_ms << " / " << s.encode_image_ms << " |\n"
      << "| detection, ms per frame and phrase: CPU / wall | " << s.detect_cpu_ms << " / "
      << s.detect_ms << " |\n";
  return out.str();
}

}  // namespace vlpg::server
