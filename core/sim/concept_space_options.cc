#include "core/sim/concept_space_options.h"

#include "core/options/option_checks.h"

namespace vlpg {

std::vector<std::vector<std::string>> builtin_confusable_groups() {
  return {
      {"oven", "stove", "cooking bench", "microwave", "range hood"},
      {"television", "tv cabinet", "monitor"},
      {"sofa", "couch", "armchair", "beanbag"},
      {"bed", "cradle"},
      {"chair", "bar stool", "stool"},
      {"table", "coffee table", "kitchen table", "desk", "reading desk"},
      {"lamp", "bedside lamp", "ceiling light", "chandelier"},
      {"cabinet", "kitchen cabinet", "wardrobe", "night stand", "shoe rack"},
  };
}

void ConceptSpaceOptions::validate() const {
  const OptionChecks checks("ConceptSpaceOptions");
  checks.require(dim > 0, "dim", dim, "> 0");
  checks.require(group_similarity >= 0.0 && group_similarity < 1.0, "group_similarity",
                 group_similarity, "in [0, 1)");
  checks.require(alias_noise >= 0.0 && alias_noise < 1.0, "alias_noise", alias_noise, "in [0, 1)");
  for (std::size_t g = 0; g < extra_confusable_groups.size(); ++g) {
    const std::vector<std::string>& group = extra_confusable_groups[g];
    bool has_empty_word = false;
    for (const std::string& word : group)
      has_empty_word = has_empty_word || word.find_first_not_of(" \t") == std::string::npos;
    if (group.size() < 2 || has_empty_word) {
      checks.fail("extra_confusable_groups[" + std::to_string(g) + "]",
                  "must hold at least two non-empty words, got " + std::to_string(group.size()) +
                      " word(s)");
    }
  }
}

}  // namespace vlpg
