#include "server/cli/eval_suite.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>

#include "core/eval/eval_labels.h"
#include "core/eval/suite_statistics.h"
#include "core/eval/suite_tables.h"
#include "server/cli/eval_file_error.h"
#include "server/cli/suite_figure.h"

namespace vlpg::server {
namespace {

using Classes = std::map<std::pair<std::string, std::string>, SuiteQuery>;

Classes classes_of(const std::vector<SuiteWorld>& worlds) {
  Classes classes;
  for (const SuiteWorld& w : worlds) {
    for (const SuiteQuery& q : w.queries) classes[{w.name, q.object}] = q;
  }
  return classes;
}

std::string class_tables(const std::vector<EpisodeRecord>& records, const Classes& classes) {
  const std::vector<std::string> methods = ordered_methods(records);
  const auto lookup = [&](const EpisodeRecord& r) -> const SuiteQuery* {
    const auto it = classes.find({r.world, r.object});
    return it == classes.end() ? nullptr : &it->second;
  };
  const auto by_size = summarize_over_worlds(records, [&](const EpisodeRecord& r) {
    const SuiteQuery* q = lookup(r);
    return q ? std::optional<std::string>(q->size_class) : std::nullopt;
  });
  const auto by_height = summarize_over_worlds(records, [&](const EpisodeRecord& r) {
    const SuiteQuery* q = lookup(r);
    return q ? std::optional<std::string>(q->height_class) : std::nullopt;
  });
  return "## SAE per object size\n\nLongest footprint side: small < 0.5 m, medium < 1.2 m, "
         "large from 1.2 m. Cells: SAE ± 95% interval over worlds (worlds with such an "
         "object).\n\n" +
         suite_group_table("Size", {"small", "medium", "large"}, by_size, methods) +
         "\n## SAE per object height\n\nBy the object's lowest point: floor (< 0.3 m), raised "
         "(0.3-1.0 m: on tables, counters, low shelves or low on a wall), high (from 1.0 m: "
         "wall-mounted, top shelves, ceiling).\n\n" +
         suite_group_table("Height", {"floor", "raised", "high"}, by_height, methods) + "\n";
}

}  // namespace

std::vector<SuiteWorld> selected_suite_worlds(const EvalCommandOptions& o) {
  std::vector<SuiteWorld> selected;
  for (SuiteWorld& w : load_suite(o.suite)) {
    const bool wanted = o.split == "all" || (o.split == "held_out") == w.held_out;
    if (!wanted || (o.max_worlds > 0 && static_cast<int>(selected.size()) >= o.max_worlds)) {
      continue;
    }
    selected.push_back(std::move(w));
  }
  return selected;
}

std::string suite_report_markdown(const std::vector<EpisodeRecord>& records,
                                  const std::vector<SuiteWorld>& worlds,
                                  const std::string& command_line, double wall_time_s) {
  std::string names;
  for (const SuiteWorld& w : worlds) names += (names.empty() ? "" : ", ") + w.name;
  char wall[64];
  std::snprintf(wall, sizeof(wall), "%.1f min", wall_time_s / 60.0);
  std::string md = "# VLPG-Nav evaluation over a world suite\n\n- Worlds (" +
                   std::to_string(worlds.size()) + "): " + names +
                   "\n- Episodes: " + std::to_string(records.size()) + "\n- Wall time: " + wall +
                   "\n\n";
  if (!command_line.empty()) md += "```\n" + command_line + "\n```\n\n";
  md +=
      "Each world's episodes of a method give one SAE (paper eq. 8); the tables average those "
      "over worlds with a 95% Student-t interval over worlds (n_worlds - 1 dof). Each world's "
      "own report is <world>/report.md.\n\n## SAE per method\n\n" +
      suite_summary_table(records) + "\n![SAE per method over worlds](suite.png)\n\n" +
      class_tables(records, classes_of(worlds)) + "## SAE per world\n\n" +
      suite_world_table(records) + "\n## Objects not queried\n\n";
  for (const SuiteWorld& w : worlds) {
    for (const auto& [object, reason] : w.unfindable)
      md += "- " + w.name + " " + object + ": " + reason + "\n";
  }
  return md;
}

std::vector<EpisodeRecord> run_eval_suite(const EvalCommandOptions& o, std::ostream& progress) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<SuiteWorld> worlds = selected_suite_worlds(o);
  if (worlds.empty()) {
    throw std::runtime_error("eval --suite: " + o.suite.string() + " has no " + o.split + " world");
  }
  std::vector<EpisodeRecord> records;
  for (const SuiteWorld& w : worlds) {
    EvalCommandOptions one = o;
    one.suite.clear();
    one.world = o.suite / w.name;
    one.out = o.out / w.name;
    one.db = one.out / "graph.sqlite";
    one.start = w.start;
    one.objects.clear();
    for (const SuiteQuery& q : w.queries) one.objects.push_back(q.object);
    one.command_line.clear();
    progress << "eval --suite: " << w.name << " (" << w.queries.size() << " objects)\n";
    std::vector<EpisodeRecord> r = run_eval(one, progress);
    records.insert(records.end(), r.begin(), r.end());
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::filesystem::path report = o.out / "suite.md";
  std::ofstream out(report, std::ios::trunc);
  out << suite_report_markdown(records, worlds, o.command_line, wall);
  out.flush();
  if (!out) throw EvalFileError(report, 0, "(file)", "could not be written");
  std::vector<SuiteSummary> all = summarize_over_worlds(
      records, [&](const EpisodeRecord&) { return std::optional<std::string>("all"); });
  const Classes classes = classes_of(worlds);
  for (const bool size : {true, false}) {
    const auto more = summarize_over_worlds(records, [&](const EpisodeRecord& r) {
      const auto it = classes.find({r.world, r.object});
      if (it == classes.end()) return std::optional<std::string>();
      return std::optional<std::string>(size ? it->second.size_class : it->second.height_class);
    });
    all.insert(all.end(), more.begin(), more.end());
  }
  write_suite_figure(all, {"all", "small", "medium", "large", "floor", "raised", "high"},
                     ordered_methods(records), o.out / "suite.png");
  progress << "eval --suite: wrote " << report.string() << "\n";
  return records;
}

}  // namespace vlpg::server
