#include "core/perception/clip/html_unescape.h"

#include <algorithm>
#include <optional>
#include <string_view>

#include "core/perception/clip/unicode_tables.h"
#include "core/perception/clip/utf8.h"  // kReplacementCharacter

namespace vlpg {
namespace {

constexpr std::size_t kMaxNameLength = 32;  // html's _charref: [^\t\n\f <&#;]{1,32}
constexpr char32_t kAboveUnicode = 0x110000;

bool is_digit(char32_t c, int base) {
  if (c >= U'0' && c <= U'9') return true;
  return base == 16 && ((c >= U'a' && c <= U'f') || (c >= U'A' && c <= U'F'));
}

char32_t digit_value(char32_t c) {
  if (c <= U'9') return c - U'0';
  return (c | 0x20) - U'a' + 10;
}

// html._invalid_codepoints: replaced by nothing.
bool is_invalid_code_point(char32_t c) {
  return (c >= 0x1 && c <= 0x8) || c == 0xB || (c >= 0xE && c <= 0x1F) ||
         (c >= 0x7F && c <= 0x9F) || (c >= 0xFDD0 && c <= 0xFDEF) || (c & 0xFFFE) == 0xFFFE;
}

// What html.unescape() puts in place of the numeric reference to 'value'.
std::u32string resolve_number(char32_t value) {
  if (value == 0x0) return std::u32string(1, kReplacementCharacter);
  if (value == 0xD) return U"\r";
  if (value >= 0x80 && value <= 0x9F)
    return std::u32string(1, unicode_tables::windows_1252_c1()[value - 0x80]);
  if ((value >= 0xD800 && value <= 0xDFFF) || value >= kAboveUnicode) {
    return std::u32string(1, kReplacementCharacter);
  }
  if (is_invalid_code_point(value)) return U"";
  return std::u32string(1, value);
}

// Parses "#123;" / "#x7B;" at 'text[i]' (just after '&'); sets 'end' past it.
std::optional<std::u32string> numeric_reference(std::u32string_view text, std::size_t i,
                                                std::size_t& end) {
  if (i >= text.size() || text[i] != U'#') return std::nullopt;
  int base = 10;
  std::size_t j = i + 1;
  if (j < text.size() && (text[j] == U'x' || text[j] == U'X')) base = 16, ++j;
  const std::size_t digits_begin = j;
  char32_t value = 0;
  for (; j < text.size() && is_digit(text[j], base); ++j) {
    value = std::min<char32_t>(value * static_cast<char32_t>(base) + digit_value(text[j]),
                               kAboveUnicode);
  }
  if (j == digits_begin) return std::nullopt;
  end = j < text.size() && text[j] == U';' ? j + 1 : j;
  return resolve_number(value);
}

bool equals_ascii(std::u32string_view text, std::string_view ascii) {
  return std::equal(text.begin(), text.end(), ascii.begin(), ascii.end(),
                    [](char32_t a, char b) { return a == static_cast<unsigned char>(b); });
}

const unicode_tables::HtmlEntity* find_entity(std::u32string_view name) {
  const auto entities = unicode_tables::html_entities();
  const auto it = std::find_if(entities.begin(), entities.end(),
                               [&](const auto& entity) { return equals_ascii(name, entity.name); });
  return it == entities.end() ? nullptr : &*it;
}

bool is_name_char(char32_t c) {
  return c != U'\t' && c != U'\n' && c != U'\f' && c != U' ' && c != U'<' && c != U'&' &&
         c != U'#' && c != U';';
}

// Parses a named reference at 'text[i]' (just after '&') as html.unescape() does.
std::optional<std::u32string> named_reference(std::u32string_view text, std::size_t i,
                                              std::size_t& end) {
  std::size_t j = i;
  while (j < text.size() && j - i < kMaxNameLength && is_name_char(text[j])) ++j;
  if (j == i) return std::nullopt;
  const std::u32string_view name = text.substr(i, j - i);
  const bool has_semicolon = j < text.size() && text[j] == U';';
  end = has_semicolon ? j + 1 : j;
  if (const auto* entity = find_entity(name); entity && (has_semicolon || entity->legacy)) {
    return std::u32string(1, entity->code_point);
  }
  // The longest legacy name that is a proper prefix (of at least 2 characters) of "name;".
  const std::size_t whole = name.size() + (has_semicolon ? 1 : 0);
  for (std::size_t length = std::min(whole - 1, name.size()); length >= 2; --length) {
    const auto* entity = find_entity(name.substr(0, length));
    if (entity && entity->legacy) {
      std::u32string out(1, entity->code_point);
      out.append(text.substr(i + length, end - i - length));
      return out;
    }
  }
  return std::nullopt;
}

}  // namespace

std::u32string html_unescape(std::u32string_view text) {
  std::u32string out;
  out.reserve(text.size());
  std::size_t i = 0;
  while (i < text.size()) {
    if (text[i] != U'&') {
      out.push_back(text[i++]);
      continue;
    }
    std::size_t end = i + 1;
    auto replacement = numeric_reference(text, i + 1, end);
    if (!replacement) replacement = named_reference(text, i + 1, end);
    if (replacement) {
      out.append(*replacement);
      i = end;
    } else {
      out.push_back(text[i++]);
    }
  }
  return out;
}

}  // namespace vlpg
