#include "core/eval/suite_tables.h"

#include <cstdio>

#include "core/eval/eval_labels.h"
#include "core/eval/eval_tables.h"

namespace vlpg {
namespace {

std::string row(const std::vector<std::string>& cells) {
  std::string line = "|";
  for (const std::string& c : cells) line += " " + c + " |";
  return line + "\n";
}

std::string header(const std::vector<std::string>& cells) {
  std::string rule = "|";
  for (std::size_t i = 0; i < cells.size(); ++i) rule += i == 0 ? " --- |" : " ---: |";
  return row(cells) + rule + "\n";
}

std::string fixed2(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.2f", v);
  return buffer;
}

}  // namespace

std::string suite_summary_table(const std::vector<EpisodeRecord>& records) {
  if (records.empty()) return "";
  std::string md = header({"Method", "Worlds", "Episodes", "SAE (↑)", "Success rate"});
  for (const SuiteSummary& s : summarize_over_worlds(records)) {
    md += row({method_display_name(s.method), std::to_string(s.worlds), std::to_string(s.episodes),
               format_interval(s.sae, 2), format_interval(s.success_rate, 2)});
  }
  return md;
}

std::string suite_group_table(const std::string& first_header,
                              const std::vector<std::string>& groups,
                              const std::vector<SuiteSummary>& summaries,
                              const std::vector<std::string>& methods) {
  if (summaries.empty()) return "";
  std::vector<std::string> cells = {first_header};
  for (const std::string& m : methods) cells.push_back(method_display_name(m));
  std::string md = header(cells);
  for (const std::string& group : groups) {
    std::vector<std::string> line = {group};
    for (const std::string& m : methods) {
      std::string cell = "-";
      for (const SuiteSummary& s : summaries) {
        if (s.method == m && s.group == group) {
          cell = format_interval(s.sae, 2) + " (" + std::to_string(s.worlds) + ")";
        }
      }
      line.push_back(cell);
    }
    md += row(line);
  }
  return md;
}

std::string suite_world_table(const std::vector<EpisodeRecord>& records) {
  if (records.empty()) return "";
  const std::vector<std::string> methods = ordered_methods(records);
  std::vector<std::string> cells = {"World"};
  for (const std::string& m : methods) cells.push_back(method_display_name(m));
  std::string md = header(cells);
  const auto first = sae_per_world(records, methods.front());
  for (const auto& [world, unused] : first) {
    std::vector<std::string> line = {world};
    for (const std::string& m : methods) {
      std::string cell = "-";
      for (const auto& [w, value] : sae_per_world(records, m)) {
        if (w == world) cell = fixed2(value);
      }
      line.push_back(cell);
    }
    md += row(line);
  }
  return md;
}

}  // namespace vlpg
