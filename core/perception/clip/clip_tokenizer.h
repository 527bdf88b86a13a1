#ifndef VLPG_CORE_PERCEPTION_CLIP_CLIP_TOKENIZER_H_
#define VLPG_CORE_PERCEPTION_CLIP_CLIP_TOKENIZER_H_

#include <array>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace vlpg {

// The BPE merges file cannot be read or does not have CLIP's layout; the message names the file
// and, where one is at fault, the line.
class ClipTokenizerError : public std::runtime_error {
 public:
  explicit ClipTokenizerError(const std::string& message);
};

// CLIP's byte-level BPE tokenizer (openai/CLIP clip/simple_tokenizer.py): HTML-unescapes twice,
// collapses whitespace, lower-cases as Python's str.lower(), splits with CLIP's pattern (special
// tokens, contractions, letter runs, single digits, punctuation runs), maps each word's UTF-8
// bytes to CLIP's byte symbols and applies the merges by rank. ftfy.fix_text is taken as the
// identity (it is on NFC text). Immutable after load(); safe for concurrent const use.
class ClipTokenizer {
 public:
  // Reads the gzip-compressed merges list 'bpe_merges_gz' (bpe_simple_vocab_16e6.txt.gz: a header
  // line, then one "left right" merge per line, of which the first 48894 are used).
  // Throws ClipTokenizerError naming the file, and the line for a malformed one.
  static ClipTokenizer load(const std::filesystem::path& bpe_merges_gz);

  // BPE ids of 'text' (UTF-8), without start and end tokens.
  std::vector<int> encode(std::string_view text) const;
  // kStartOfText, encode('text'), kEndOfText, cut to 'context_length' with the last id set to
  // kEndOfText and zero-padded to 'context_length' (clip.tokenize(truncate=True)).
  // Throws std::invalid_argument if 'context_length' < 1.
  std::vector<int> tokenize(std::string_view text, int context_length = 77) const;

  static constexpr int kStartOfText = 49406;
  static constexpr int kEndOfText = 49407;

 private:
  // Merges used from the file: 49152 - 256 - 2, which makes the vocabulary 49408 ids.
  static constexpr int kMergeCount = 49152 - 256 - 2;

  ClipTokenizer() = default;
  // Appends the ids of one pre-tokenized 'word' (its UTF-8 bytes) to 'ids'.
  void append_word_ids(std::string_view word, std::vector<int>& ids) const;
  // The symbols BPE makes of one pre-tokenized 'word' (its UTF-8 bytes), the last ending "</w>".
  std::vector<std::string> bpe(std::string_view word) const;

  std::array<std::string, 256> byte_symbols_;         // byte -> its symbol, UTF-8
  std::unordered_map<std::string, int> ids_;          // symbol -> id
  std::unordered_map<std::string, int> merge_ranks_;  // "left right" -> rank
};

}  // namespace vlpg

#endif  // VLPG_CORE_PERCEPTION_CLIP_CLIP_TOKENIZER_H_
