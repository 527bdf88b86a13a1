#include "core/sim/object_match.h"

#include <algorithm>
#include <string>

#include "core/sim/concept_space.h"

namespace vlpg {

bool object_named_by(const WorldObject& object, std::string_view phrase) {
  const std::string wanted = normalize_words(phrase);
  if (normalize_words(object.category) == wanted) return true;
  return std::any_of(object.aliases.begin(), object.aliases.end(),
                     [&](const std::string& alias) { return normalize_words(alias) == wanted; });
}

std::vector<std::int32_t> objects_named_by(const std::vector<WorldObject>& objects,
                                           std::string_view phrase) {
  std::vector<std::int32_t> named;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    if (object_named_by(objects[i], phrase)) named.push_back(static_cast<std::int32_t>(i));
  }
  return named;
}

}  // namespace vlpg
