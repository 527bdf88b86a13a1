#include "core/perception/clip/clip_text_normalizer.h"

#include <array>

#include "core/perception/clip/html_unescape.h"
#include "core/perception/clip/unicode_class.h"
#include "core/perception/clip/utf8.h"

namespace vlpg {
namespace {

// The alternatives of CLIP's pattern tried before the letter / digit / punctuation classes, in the
// pattern's order (the first that matches wins, as in a regex alternation).
constexpr std::array<std::u32string_view, 9> kLiteralAlternatives = {
    U"<|startoftext|>", U"<|endoftext|>", U"'s", U"'t", U"'re", U"'ve", U"'m", U"'ll", U"'d"};

std::u32string_view strip_python_space(std::u32string_view text) {
  while (!text.empty() && is_python_space(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_python_space(text.back())) text.remove_suffix(1);
  return text;
}

std::u32string collapse_white_space(std::u32string_view text) {
  std::u32string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    if (!is_unicode_white_space(text[i])) {
      out.push_back(text[i++]);
      continue;
    }
    out.push_back(U' ');
    while (i < text.size() && is_unicode_white_space(text[i])) ++i;
  }
  return out;
}

bool is_other(char32_t c) {
  return !is_unicode_white_space(c) && !is_unicode_letter(c) && !is_unicode_number(c);
}

// Length of the match of CLIP's pattern at 'text[i]', or 0 if none starts there.
std::size_t match_length(std::u32string_view text, std::size_t i) {
  const std::u32string_view rest = text.substr(i);
  for (const std::u32string_view literal : kLiteralAlternatives) {
    if (rest.starts_with(literal)) return literal.size();
  }
  std::size_t j = i;
  if (is_unicode_letter(text[i])) {
    while (j < text.size() && is_unicode_letter(text[j])) ++j;
  } else if (is_unicode_number(text[i])) {
    j = i + 1;
  } else {
    while (j < text.size() && is_other(text[j])) ++j;
  }
  return j - i;
}

}  // namespace

std::u32string normalize_clip_text(std::string_view text) {
  const std::u32string unescaped = html_unescape(html_unescape(decode_utf8(text)));
  const std::u32string collapsed = collapse_white_space(strip_python_space(unescaped));
  return python_lower(strip_python_space(collapsed));
}

std::vector<std::u32string_view> split_clip_words(std::u32string_view text) {
  std::vector<std::u32string_view> words;
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t length = match_length(text, i);
    if (length == 0) {
      ++i;
    } else {
      words.push_back(text.substr(i, length));
      i += length;
    }
  }
  return words;
}

}  // namespace vlpg
