#ifndef VLPG_CORE_PERCEPTION_CLIP_UNICODE_CLASS_H_
#define VLPG_CORE_PERCEPTION_CLIP_UNICODE_CLASS_H_

#include <string>

namespace vlpg {

// The Unicode classes CLIP's tokenizer uses, as Python 3.11 (Unicode 14) classifies them.

// \p{L}: general category L (Lu, Ll, Lt, Lm, Lo).
bool is_unicode_letter(char32_t c);
// \p{N}: general category N (Nd, Nl, No).
bool is_unicode_number(char32_t c);
// \s of the regex module: the White_Space property.
bool is_unicode_white_space(char32_t c);
// Python's str.isspace(), which str.strip() removes: White_Space plus U+001C..U+001F.
bool is_python_space(char32_t c);

// Python's str.lower() of 'text': the 1:1 mappings, U+0130 to "i" U+0307, and capital sigma to
// final sigma at the end of a word (approximation: after a letter, not before one).
std::u32string python_lower(std::u32string_view text);

}  // namespace vlpg

#endif  // VLPG_CORE_PERCEPTION_CLIP_UNICODE_CLASS_H_
