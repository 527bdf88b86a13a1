#ifndef VLPG_CORE_PERCEPTION_CLIP_UTF8_H_
#define VLPG_CORE_PERCEPTION_CLIP_UTF8_H_

#include <string>
#include <string_view>

namespace vlpg {

// Stands in for each byte of a string that does not start a well-formed UTF-8 sequence (stray
// continuation bytes, truncated, overlong or surrogate encodings, values above U+10FFFF).
inline constexpr char32_t kReplacementCharacter = 0xFFFD;

// Decodes 'utf8' into code points; malformed bytes each become kReplacementCharacter.
std::u32string decode_utf8(std::string_view utf8);

// Appends the UTF-8 encoding of 'code_point' (<= U+10FFFF) to 'out'.
void append_utf8(char32_t code_point, std::string& out);

// Encodes 'text' as UTF-8.
std::string encode_utf8(std::u32string_view text);

}  // namespace vlpg

#endif  // VLPG_CORE_PERCEPTION_CLIP_UTF8_H_
