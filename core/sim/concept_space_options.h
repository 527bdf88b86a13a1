#ifndef VLPG_CORE_SIM_CONCEPT_SPACE_OPTIONS_H_
#define VLPG_CORE_SIM_CONCEPT_SPACE_OPTIONS_H_

#include <cstdint>
#include <string>
#include <vector>

namespace vlpg {

// Categories a VL model confuses with one another, e.g. {oven, stove, microwave}: members share a
// component of their concept vectors. Matched case-insensitively against categories and aliases.
std::vector<std::vector<std::string>> builtin_confusable_groups();

// The shape of the simulated embedding space (docs/architecture.md, "Choices the paper leaves
// open": simulated encoder and detector).
struct ConceptSpaceOptions {
  int dim = 512;                   // Embedding length, as CLIP ViT-B/32.
  std::uint64_t seed = 7;          // Seeds every concept vector.
  double group_similarity = 0.35;  // Cosine between two categories of one confusable group, [0, 1).
  double alias_noise = 0.1;        // Norm of an alias's offset from its category concept, [0, 1).
  // Groups added to builtin_confusable_groups(), each of at least two non-empty words.
  std::vector<std::vector<std::string>> extra_confusable_groups;

  // Throws std::invalid_argument naming the offending field and value.
  void validate() const;
};

}  // namespace vlpg

#endif  // VLPG_CORE_SIM_CONCEPT_SPACE_OPTIONS_H_
