#include "core/eval/eval_tables.h"

#include <cmath>
#include <functional>
#include <sstream>

#include "core/eval/eval_labels.h"
#include "core/eval/eval_statistics.h"

namespace vlpg {
namespace {

std::string fixed(double value, int decimals) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(decimals);
  // Keeps "-0.00" out of the tables.
  out << (std::abs(value) < 0.5 * std::pow(10.0, -decimals) ? 0.0 : value);
  return out.str();
}

std::string row(const std::vector<std::string>& cells) {
  std::string line = "|";
  for (const std::string& c : cells) line += " " + c + " |";
  return line + "\n";
}

std::string header(const std::string& first, const std::vector<std::string>& methods) {
  std::vector<std::string> cells{first};
  for (const std::string& m : methods) cells.push_back(method_display_name(m));
  std::string rule = "|";
  for (std::size_t i = 0; i < cells.size(); ++i) rule += i == 0 ? " --- |" : " ---: |";
  return row(cells) + rule + "\n";
}

using Cell = std::function<std::string(const EvalSummary*)>;

// Rows 'groups' x columns methods of 'summaries' (by method and group), each cell from 'cell'.
std::string grouped_table(const std::string& first, const std::vector<std::string>& methods,
                          const std::vector<std::string>& groups,
                          const std::vector<EvalSummary>& summaries,
                          const std::function<std::string(const std::string&)>& group_label,
                          const Cell& cell) {
  std::string text = header(first, methods);
  for (const std::string& g : groups) {
    std::vector<std::string> cells{group_label(g)};
    for (const std::string& m : methods) cells.push_back(cell(find_summary(summaries, m, g)));
    text += row(cells);
  }
  return text;
}

std::string optional_cell(const std::optional<double>& value, int decimals) {
  return value ? fixed(*value, decimals) : "-";
}

}  // namespace

std::string format_interval(const MeanInterval& value, int decimals) {
  if (!value.half_width) return fixed(value.mean, decimals);
  return fixed(value.mean, decimals) + " ± " + fixed(*value.half_width, decimals);
}

std::string pixel_error_table(const std::vector<EpisodeRecord>& records) {
  if (records.empty()) return "";
  return grouped_table("Object Prompts", ordered_methods(records), ordered_objects(records),
                       summarize_by_method_and_object(records), object_display_name,
                       [](const EvalSummary* s) {
                         return s ? optional_cell(s->pixel_error_px, 0) : std::string("-");
                       });
}

std::string angular_error_table(const std::vector<EpisodeRecord>& records) {
  if (records.empty()) return "";
  const std::vector<std::string> methods = ordered_methods(records);
  std::string text = grouped_table(
      "Object Prompts", methods, ordered_objects(records), summarize_by_method_and_object(records),
      object_display_name, [](const EvalSummary* s) {
        return s ? optional_cell(s->angular_error_deg, 2) : std::string("-");
      });
  const std::vector<EvalSummary> by_method = summarize_by_method(records);
  std::vector<std::string> cells{"**SAE (↑)**"};
  for (const std::string& m : methods) {
    cells.push_back("**" + format_interval(find_summary(by_method, m)->sae, 2) + "**");
  }
  return text + row(cells);
}

std::string summary_table(const std::vector<EpisodeRecord>& records) {
  if (records.empty()) return "";
  std::string text = row({"Method", "Episodes", "Seeds", "SAE (↑)", "Success rate",
                          "Path length (m)", "Sim time (s)", "Replans", "Clusters tried"});
  text += "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  for (const EvalSummary& s : summarize_by_method(records)) {
    text += row({method_display_name(s.method), std::to_string(s.episodes), std::to_string(s.seeds),
                 format_interval(s.sae, 2), format_interval(s.success_rate, 2),
                 format_interval(s.path_length_m, 1), format_interval(s.sim_time_s, 1),
                 format_interval(s.replans, 2), format_interval(s.clusters_tried, 2)});
  }
  return text;
}

std::string perturbation_table(const std::vector<EpisodeRecord>& records) {
  if (records.empty()) return "";
  return grouped_table(
      "Perturbation", ordered_methods(records), ordered_perturbations(records),
      summarize_by_method_and_perturbation(records), [](const std::string& p) { return p; },
      [](const EvalSummary* s) { return s ? format_interval(s->sae, 2) : std::string("-"); });
}

}  // namespace vlpg
