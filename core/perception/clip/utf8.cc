#include "core/perception/clip/utf8.h"

#include <cstdint>

namespace vlpg {
namespace {

bool is_continuation(unsigned char byte) { return (byte & 0xC0) == 0x80; }

// Decodes the sequence starting at 'utf8[i]', or returns 0 bytes consumed if it is malformed.
int decode_one(std::string_view utf8, std::size_t i, char32_t& code_point) {
  const auto lead = static_cast<unsigned char>(utf8[i]);
  int length = 0;
  char32_t value = 0;
  char32_t smallest = 0;  // Below this the encoding is overlong.
  if (lead < 0x80) {
    code_point = lead;
    return 1;
  } else if ((lead & 0xE0) == 0xC0) {
    length = 2, value = lead & 0x1Fu, smallest = 0x80;
  } else if ((lead & 0xF0) == 0xE0) {
    length = 3, value = lead & 0x0Fu, smallest = 0x800;
  } else if ((lead & 0xF8) == 0xF0) {
    length = 4, value = lead & 0x07u, smallest = 0x10000;
  } else {
    return 0;
  }
  if (i + static_cast<std::size_t>(length) > utf8.size()) return 0;
  for (int k = 1; k < length; ++k) {
    const auto byte = static_cast<unsigned char>(utf8[i + static_cast<std::size_t>(k)]);
    if (!is_continuation(byte)) return 0;
    value = (value << 6) | (byte & 0x3Fu);
  }
  if (value < smallest || value > 0x10FFFF || (value >= 0xD800 && value <= 0xDFFF)) return 0;
  code_point = value;
  return length;
}

}  // namespace

std::u32string decode_utf8(std::string_view utf8) {
  std::u32string out;
  out.reserve(utf8.size());
  std::size_t i = 0;
  while (i < utf8.size()) {
    char32_t code_point = 0;
    const int consumed = decode_one(utf8, i, code_point);
    out.push_back(consumed > 0 ? code_point : kReplacementCharacter);
    i += consumed > 0 ? static_cast<std::size_t>(consumed) : 1;
  }
  return out;
}

void append_utf8(char32_t code_point, std::string& out) {
  const auto c = static_cast<std::uint32_t>(code_point);
  auto push = [&out](std::uint32_t byte) { out.push_back(static_cast<char>(byte)); };
  if (c < 0x80) {
    push(c);
  } else if (c < 0x800) {
    push(0xC0 | (c >> 6));
    push(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    push(0xE0 | (c >> 12));
    push(0x80 | ((c >> 6) & 0x3F));
    push(0x80 | (c & 0x3F));
  } else {
    push(0xF0 | (c >> 18));
    push(0x80 | ((c >> 12) & 0x3F));
    push(0x80 | ((c >> 6) & 0x3F));
    push(0x80 | (c & 0x3F));
  }
}

std::string encode_utf8(std::u32string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char32_t c : text) append_utf8(c, out);
  return out;
}

}  // namespace vlpg
