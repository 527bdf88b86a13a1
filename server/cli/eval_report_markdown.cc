#include "server/cli/eval_report_markdown.h"

#include <cstdint>
#include <set>
#include <sstream>

#include "core/eval/eval_labels.h"
#include "core/eval/eval_tables.h"

namespace vlpg::server {
namespace {

std::string joined(const std::vector<std::string>& items, const std::string& separator) {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : separator) + item;
  return out;
}

std::string report_header(const std::vector<EpisodeRecord>& records,
                          const std::vector<std::string>& commands) {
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
  if (!commands.empty()) out << "```\n" << joined(commands, "\n") << "\n```\n\n";
  out << "SAE is paper eq. 8 with dtheta_max = 90 deg; success means an instance of the object is "
         "in the camera FOV, unoccluded and within range at the true end pose. Intervals are "
         "95% Student-t over seeds (each seed's episodes aggregated first); none with one "
         "seed.\n\n";
  return out.str();
}

}  // namespace

std::string eval_report_markdown(const std::vector<EpisodeRecord>& records,
                                 const std::vector<std::string>& commands,
                                 const std::vector<std::string>& grid_figures,
                                 const std::vector<std::string>& skipped_objects) {
  std::string md = report_header(records, commands);
  if (!skipped_objects.empty()) {
    md += "Objects not evaluated (no pose the robot can reach sees them):\n\n";
    for (const std::string& s : skipped_objects) md += "- " + s + "\n";
    md += "\n";
  }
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

}  // namespace vlpg::server
