#include "core/perception/query_prompt.h"

namespace vlpg {

std::string object_prompt(std::string_view object) { return "A photo of " + std::string(object); }

std::string other_prompt() { return object_prompt("something else"); }

}  // namespace vlpg
