#ifndef VLPG_CORE_PERCEPTION_CLIP_UNICODE_TABLES_H_
#define VLPG_CORE_PERCEPTION_CLIP_UNICODE_TABLES_H_

#include <span>

// Sorted Unicode and HTML tables from Python's unicodedata (generated into unicode_tables.cc by
// server/tools/generate_clip_unicode_tables.py); read through unicode_class.h.
namespace vlpg::unicode_tables {

struct CodePointRange {
  char32_t first;  // Inclusive.
  char32_t last;   // Inclusive.
};

// Code points first, first + stride, ..., <= last lower-case to themselves plus 'delta'.
struct LowerRun {
  char32_t first;
  char32_t last;
  int stride;
  int delta;
};

// A named character reference of html.unescape(), e.g. "amp" -> U+0026.
struct HtmlEntity {
  const char* name;     // Without '&' and ';'.
  char32_t code_point;  // What it stands for.
  bool legacy;          // Also matches without the ';' (and as a prefix of a longer name).
};

std::span<const CodePointRange> letter_ranges();  // General category L*.
std::span<const CodePointRange> number_ranges();  // General category N*.
std::span<const LowerRun> lower_runs();           // Python's str.lower(), 1:1 mappings.
std::span<const HtmlEntity> html_entities();      // A subset, sorted by name (see the script).
std::span<const char32_t> windows_1252_c1();      // &#128; .. &#159; as html.unescape() maps them.

}  // namespace vlpg::unicode_tables

#endif  // VLPG_CORE_PERCEPTION_CLIP_UNICODE_TABLES_H_
