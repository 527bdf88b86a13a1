#ifndef VLPG_CORE_PERCEPTION_CLIP_CLIP_TEXT_NORMALIZER_H_
#define VLPG_CORE_PERCEPTION_CLIP_CLIP_TEXT_NORMALIZER_H_

#include <string>
#include <string_view>
#include <vector>

namespace vlpg {

// The text CLIP's tokenizer splits, from the UTF-8 'text': whitespace_clean(basic_clean(text))
// .lower() of clip/simple_tokenizer.py. basic_clean: ftfy.fix_text (the identity here; it is on
// NFC text), html.unescape twice, strip. whitespace_clean: runs of \s to one space, strip.
std::u32string normalize_clip_text(std::string_view text);

// CLIP's pre-tokenization of 'text' (already normalized): the successive matches of
//   <|startoftext|>|<|endoftext|>|'s|'t|'re|'ve|'m|'ll|'d|[\p{L}]+|[\p{N}]|[^\s\p{L}\p{N}]+
// Whitespace between matches is dropped. The views point into 'text'.
std::vector<std::u32string_view> split_clip_words(std::u32string_view text);

}  // namespace vlpg

#endif  // VLPG_CORE_PERCEPTION_CLIP_CLIP_TEXT_NORMALIZER_H_
