#include "core/perception/clip/clip_tokenizer.h"

#include <zlib.h>

#include <cctype>
#include <limits>
#include <string>
#include <utility>

#include "core/perception/clip/clip_text_normalizer.h"
#include "core/perception/clip/utf8.h"

namespace vlpg {
namespace {

constexpr std::string_view kEndOfWord = "</w>";
constexpr std::string_view kStartOfTextSymbol = "<|startoftext|>";
constexpr std::string_view kEndOfTextSymbol = "<|endoftext|>";
constexpr int kByteCount = 256;

// CLIP's bytes_to_unicode(): the printable bytes stand for themselves, the others for U+0100 on,
// in byte order. Returns the bytes in vocabulary order and each byte's symbol.
std::vector<int> bytes_in_vocabulary_order(std::array<std::string, kByteCount>& symbols) {
  std::vector<int> order;
  std::array<bool, kByteCount> printable{};
  for (int b = 0; b < kByteCount; ++b) {
    printable[b] = (b >= '!' && b <= '~') || (b >= 0xA1 && b <= 0xAC) || (b >= 0xAE && b <= 0xFF);
    if (printable[b]) order.push_back(b);
  }
  char32_t next_substitute = 0x100;
  for (int b = 0; b < kByteCount; ++b) {
    if (!printable[b]) order.push_back(b);
    const char32_t code_point = printable[b] ? static_cast<char32_t>(b) : next_substitute++;
    append_utf8(code_point, symbols[b]);
  }
  return order;
}

std::string read_gzip(const std::filesystem::path& path) {
  gzFile file = gzopen(path.c_str(), "rb");
  if (file == nullptr) throw ClipTokenizerError("cannot open BPE merges file " + path.string());
  std::string content;
  std::array<char, 1 << 16> buffer{};
  int read = 0;
  while ((read = gzread(file, buffer.data(), static_cast<unsigned>(buffer.size()))) > 0) {
    content.append(buffer.data(), static_cast<std::size_t>(read));
  }
  int error = Z_OK;
  const std::string message = read < 0 ? gzerror(file, &error) : "";
  gzclose(file);
  if (read < 0) {
    throw ClipTokenizerError("cannot decompress BPE merges file " + path.string() + ": " + message);
  }
  return content;
}

std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  for (std::size_t begin = 0;;) {
    const std::size_t end = text.find('\n', begin);
    lines.push_back(text.substr(begin, end == std::string_view::npos ? end : end - begin));
    if (end == std::string_view::npos) return lines;
    begin = end + 1;
  }
}

// Python's str.split() of an ASCII-spaced merge line.
std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    const std::size_t begin = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i > begin) fields.push_back(line.substr(begin, i - begin));
  }
  return fields;
}

// The key of the merge of 'left' and 'right' in merge_ranks_.
void set_merge_key(std::string_view left, std::string_view right, std::string& key) {
  key.assign(left);
  key += ' ';
  key.append(right);
}

}  // namespace

ClipTokenizerError::ClipTokenizerError(const std::string& message) : std::runtime_error(message) {}

ClipTokenizer ClipTokenizer::load(const std::filesystem::path& bpe_merges_gz) {
  const std::string content = read_gzip(bpe_merges_gz);
  const std::vector<std::string_view> lines = split_lines(content);
  if (lines.size() < static_cast<std::size_t>(kMergeCount) + 1) {
    throw ClipTokenizerError("BPE merges file " + bpe_merges_gz.string() + " has " +
                             std::to_string(lines.size()) + " lines; CLIP's needs a header and " +
                             std::to_string(kMergeCount) + " merges");
  }
  ClipTokenizer tokenizer;
  int next_id = 0;
  auto add_symbol = [&](std::string symbol) {
    tokenizer.ids_.insert_or_assign(std::move(symbol), next_id++);
  };
  const std::vector<int> order = bytes_in_vocabulary_order(tokenizer.byte_symbols_);
  for (const int b : order) add_symbol(tokenizer.byte_symbols_[b]);
  for (const int b : order) add_symbol(tokenizer.byte_symbols_[b] + std::string(kEndOfWord));
  for (int rank = 0; rank < kMergeCount; ++rank) {
    const std::size_t line_index = static_cast<std::size_t>(rank) + 1;  // Line 1 is the header.
    const std::vector<std::string_view> fields = split_fields(lines[line_index]);
    if (fields.size() != 2) {
      throw ClipTokenizerError(
          "BPE merges file " + bpe_merges_gz.string() + " line " + std::to_string(line_index + 1) +
          ": expected \"left right\", got \"" + std::string(lines[line_index]) + "\"");
    }
    std::string key;
    set_merge_key(fields[0], fields[1], key);
    tokenizer.merge_ranks_.insert_or_assign(std::move(key), rank);
    add_symbol(std::string(fields[0]).append(fields[1]));
  }
  add_symbol(std::string(kStartOfTextSymbol));
  add_symbol(std::string(kEndOfTextSymbol));
  return tokenizer;
}

std::vector<std::string> ClipTokenizer::bpe(std::string_view word) const {
  std::vector<std::string> symbols;
  if (word.empty()) return symbols;
  for (const char byte : word) symbols.push_back(byte_symbols_[static_cast<unsigned char>(byte)]);
  symbols.back() += kEndOfWord;
  std::string key;
  while (symbols.size() > 1) {
    int best_rank = std::numeric_limits<int>::max();
    std::size_t best = 0;
    for (std::size_t i = 0; i + 1 < symbols.size(); ++i) {
      set_merge_key(symbols[i], symbols[i + 1], key);
      const auto it = merge_ranks_.find(key);
      if (it != merge_ranks_.end() && it->second < best_rank) best_rank = it->second, best = i;
    }
    if (best_rank == std::numeric_limits<int>::max()) break;
    // Merge every occurrence of the best pair, left to right, as get_pairs / bpe() do.
    const std::string left = symbols[best], right = symbols[best + 1];
    std::vector<std::string> merged;
    for (std::size_t i = 0; i < symbols.size(); ++i) {
      if (i + 1 < symbols.size() && symbols[i] == left && symbols[i + 1] == right) {
        merged.push_back(left + right);
        ++i;
      } else {
        merged.push_back(std::move(symbols[i]));
      }
    }
    symbols = std::move(merged);
  }
  return symbols;
}

void ClipTokenizer::append_word_ids(std::string_view word, std::vector<int>& ids) const {
  // The reference's BPE cache starts with these two, so they are never split.
  if (word == kStartOfTextSymbol) {
    ids.push_back(kStartOfText);
  } else if (word == kEndOfTextSymbol) {
    ids.push_back(kEndOfText);
  } else {
    for (const std::string& symbol : bpe(word)) ids.push_back(ids_.at(symbol));
  }
}

std::vector<int> ClipTokenizer::encode(std::string_view text) const {
  const std::u32string normalized = normalize_clip_text(text);
  std::vector<int> ids;
  for (const std::u32string_view word : split_clip_words(normalized)) {
    append_word_ids(encode_utf8(word), ids);
  }
  return ids;
}

std::vector<int> ClipTokenizer::tokenize(std::string_view text, int context_length) const {
  if (context_length < 1) {
    throw std::invalid_argument("CLIP context length must be >= 1, got " +
                                std::to_string(context_length));
  }
  std::vector<int> ids = {kStartOfText};
  const std::vector<int> body = encode(text);
  ids.insert(ids.end(), body.begin(), body.end());
  ids.push_back(kEndOfText);
  const auto length = static_cast<std::size_t>(context_length);
  if (ids.size() > length) {
    ids.resize(length);
    ids.back() = kEndOfText;
  }
  ids.resize(length, 0);
  return ids;
}

}  // namespace vlpg
