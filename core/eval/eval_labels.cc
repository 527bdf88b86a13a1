#include "core/eval/eval_labels.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <set>

namespace vlpg {
namespace {

struct MethodLabel {
  std::string_view method;
  std::string_view display;
};

constexpr std::array<MethodLabel, 6> kMethods = {{
    {"frontier", "Frontier (Baseline 1)"},
    {"vlpg", "VLPG (Baseline 2)"},
    {"vlpg_centering", "VLPG + centering (Baseline 3)"},
    {"vlpg_nav", "VLPG-Nav (paper)"},
    {"vlpg_nav_fallback", "VLPG-Nav + next cluster (ours)"},
    {"vlpg_nav_search", "VLPG-Nav + next cluster + search (ours)"},
}};

constexpr std::array<std::string_view, 5> kPerturbations = {"nominal", "occluded", "displaced",
                                                            "localization_noise", "random_start"};

// The distinct values of 'field' over 'records': those of 'known' in its order, then the others
// alphabetically.
template <typename Known, typename Field>
std::vector<std::string> ordered(const std::vector<EpisodeRecord>& records, const Known& known,
                                 Field field) {
  std::set<std::string> present;
  for (const EpisodeRecord& r : records) present.insert(field(r));
  std::vector<std::string> out;
  for (const std::string_view k : known) {
    if (present.erase(std::string(k)) > 0) out.emplace_back(k);
  }
  out.insert(out.end(), present.begin(), present.end());
  return out;
}

}  // namespace

std::vector<std::string> ordered_methods(const std::vector<EpisodeRecord>& records) {
  std::array<std::string_view, kMethods.size()> known;
  std::transform(kMethods.begin(), kMethods.end(), known.begin(),
                 [](const MethodLabel& m) { return m.method; });
  return ordered(records, known, [](const EpisodeRecord& r) { return r.method; });
}

std::vector<std::string> ordered_perturbations(const std::vector<EpisodeRecord>& records) {
  return ordered(records, kPerturbations, [](const EpisodeRecord& r) { return r.perturbation; });
}

std::vector<std::string> ordered_objects(const std::vector<EpisodeRecord>& records) {
  std::vector<std::string> out;
  for (const EpisodeRecord& r : records) {
    if (std::find(out.begin(), out.end(), r.object) == out.end()) out.push_back(r.object);
  }
  return out;
}

std::string method_display_name(std::string_view method) {
  for (const MethodLabel& m : kMethods) {
    if (m.method == method) return std::string(m.display);
  }
  return std::string(method);
}

std::string object_display_name(std::string_view object) {
  std::string out(object);
  bool word_start = true;
  for (char& c : out) {
    const auto u = static_cast<unsigned char>(c);
    if (word_start && std::isalpha(u)) c = static_cast<char>(std::toupper(u));
    word_start = std::isspace(u) != 0 || c == '_' || c == '-';
    if (c == '_') c = ' ';
  }
  return out;
}

}  // namespace vlpg
