#include "server/cli/eval_report_figures.h"

#include <cctype>
#include <opencv2/imgcodecs.hpp>
#include <utility>

#include "core/eval/eval_labels.h"
#include "server/cli/eval_file_error.h"

namespace vlpg::server {
namespace {

std::string file_stem(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const bool keep = std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '-';
    out += keep ? c : '_';
  }
  return out;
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

EvalFigureFiles write_eval_figures(const std::vector<EpisodeRecord>& records, const World& world,
                                   const std::filesystem::path& out_dir, int max_grid_tiles,
                                   int max_episode_figures, const GridFigureOptions& grid) {
  EvalFigureFiles figures;
  for (const std::string& method : ordered_methods(records)) {
    const std::string name = "figures/" + file_stem(method) + ".png";
    write_png(out_dir / name,
              draw_episode_grid(world, grid_episodes(records, method, max_grid_tiles),
                                method_display_name(method), grid));
    figures.files.push_back(out_dir / name);
    figures.grids.push_back(name);
  }
  for (const EpisodeRecord* r : single_episodes(records, max_episode_figures)) {
    const std::filesystem::path path =
        out_dir / "figures" /
        (file_stem(r->method) + "_" + file_stem(r->object) + "_" + file_stem(r->perturbation) +
         "_" + std::to_string(r->seed) + ".png");
    write_png(path, draw_episode_figure(world, *r, grid.tile));
    figures.files.push_back(path);
  }
  return figures;
}

}  // namespace vlpg::server
