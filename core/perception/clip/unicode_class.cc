#include "core/perception/clip/unicode_class.h"

#include <algorithm>
#include <span>

#include "core/perception/clip/unicode_tables.h"

namespace vlpg {
namespace {

using unicode_tables::CodePointRange;
using unicode_tables::LowerRun;

constexpr char32_t kCapitalDottedI = 0x130;
constexpr char32_t kCombiningDotAbove = 0x307;
constexpr char32_t kCapitalSigma = 0x3A3;
constexpr char32_t kSmallSigma = 0x3C3;
constexpr char32_t kSmallFinalSigma = 0x3C2;

bool in_ranges(std::span<const CodePointRange> ranges, char32_t c) {
  // The first range whose end is >= c is the only one that can hold c.
  const auto it = std::lower_bound(ranges.begin(), ranges.end(), c,
                                   [](const CodePointRange& r, char32_t v) { return r.last < v; });
  return it != ranges.end() && it->first <= c;
}

char32_t lower_one(char32_t c) {
  const auto runs = unicode_tables::lower_runs();
  const auto it = std::lower_bound(runs.begin(), runs.end(), c,
                                   [](const LowerRun& r, char32_t v) { return r.last < v; });
  if (it == runs.end() || it->first > c || (c - it->first) % static_cast<char32_t>(it->stride)) {
    return c;
  }
  return static_cast<char32_t>(static_cast<int>(c) + it->delta);
}

}  // namespace

bool is_unicode_letter(char32_t c) { return in_ranges(unicode_tables::letter_ranges(), c); }

bool is_unicode_number(char32_t c) { return in_ranges(unicode_tables::number_ranges(), c); }

bool is_unicode_white_space(char32_t c) {
  return (c >= 0x9 && c <= 0xD) || c == 0x20 || c == 0x85 || c == 0xA0 || c == 0x1680 ||
         (c >= 0x2000 && c <= 0x200A) || c == 0x2028 || c == 0x2029 || c == 0x202F || c == 0x205F ||
         c == 0x3000;
}

bool is_python_space(char32_t c) { return is_unicode_white_space(c) || (c >= 0x1C && c <= 0x1F); }

std::u32string python_lower(std::u32string_view text) {
  std::u32string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char32_t c = text[i];
    if (c == kCapitalDottedI) {
      out.push_back(U'i');
      out.push_back(kCombiningDotAbove);
    } else if (c == kCapitalSigma) {
      const bool after_letter = i > 0 && is_unicode_letter(text[i - 1]);
      const bool before_letter = i + 1 < text.size() && is_unicode_letter(text[i + 1]);
      out.push_back(after_letter && !before_letter ? kSmallFinalSigma : kSmallSigma);
    } else {
      out.push_back(lower_one(c));
    }
  }
  return out;
}

}  // namespace vlpg
