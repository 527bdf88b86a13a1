#ifndef VLPG_CORE_PERCEPTION_CLIP_HTML_UNESCAPE_H_
#define VLPG_CORE_PERCEPTION_CLIP_HTML_UNESCAPE_H_

#include <string>
#include <string_view>

namespace vlpg {

// Python's html.unescape() of 'text': numeric references (&#38; &#x26;, ';' optional) exactly as
// Python resolves them, named ones (&amp; &eacute; &hellip; ...) for the subset in
// unicode_tables.cc (every legacy name, matched also without ';' and as a prefix, plus a few
// common ones); any other named reference is left as it is.
std::u32string html_unescape(std::u32string_view text);

}  // namespace vlpg

#endif  // VLPG_CORE_PERCEPTION_CLIP_HTML_UNESCAPE_H_
