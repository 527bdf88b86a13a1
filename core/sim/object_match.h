#ifndef VLPG_CORE_SIM_OBJECT_MATCH_H_
#define VLPG_CORE_SIM_OBJECT_MATCH_H_

#include <cstdint>
#include <string_view>
#include <vector>

#include "core/sim/world_object.h"

namespace vlpg {

// True when 'phrase' names 'object': it equals the object's category or one of its aliases after
// normalize_words() (case and whitespace ignored). 'phrase' is an object phrase ("stove"), not a
// prompt; pass prompts through object_phrase_of_prompt() first.
bool object_named_by(const WorldObject& object, std::string_view phrase);

// The indices of the objects of 'objects' that 'phrase' names, in index order.
std::vector<std::int32_t> objects_named_by(const std::vector<WorldObject>& objects,
                                           std::string_view phrase);

}  // namespace vlpg

#endif  // VLPG_CORE_SIM_OBJECT_MATCH_H_
