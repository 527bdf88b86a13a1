#ifndef VLPG_CORE_PERCEPTION_QUERY_PROMPT_H_
#define VLPG_CORE_PERCEPTION_QUERY_PROMPT_H_

#include <string>
#include <string_view>

namespace vlpg {

// The two texts a viewpoint query embeds (paper Sec. III-B): the node score is a softmax over
// the similarity of a view to each.

// "A photo of {object}", 'object' as the user typed it.
std::string object_prompt(std::string_view object);
// "A photo of something else": the class every other object falls into.
std::string other_prompt();

}  // namespace vlpg

#endif  // VLPG_CORE_PERCEPTION_QUERY_PROMPT_H_
