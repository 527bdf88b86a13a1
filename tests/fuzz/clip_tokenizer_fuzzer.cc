// CLIP's tokenizer (core/perception/clip/clip_tokenizer) on any bytes: mission texts reach it.
// The merges list is read once, from VLPG_FUZZ_BPE (the environment variable, else the path
// compiled in).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "core/perception/clip/clip_tokenizer.h"
#include "tests/fuzz/fuzz_util.h"

namespace {

const vlpg::ClipTokenizer& tokenizer() {
  static const vlpg::ClipTokenizer loaded = [] {
    const char* path = std::getenv("VLPG_FUZZ_BPE");
    return vlpg::ClipTokenizer::load(path ? path : VLPG_FUZZ_BPE);
  }();
  return loaded;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  tokenizer();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  constexpr int kVocabulary = vlpg::ClipTokenizer::kEndOfText + 1;
  const std::string_view text = vlpg::fuzz::as_text(data, size);
  const std::vector<int> ids = tokenizer().encode(text);
  for (const int id : ids)
    vlpg::fuzz::check(id >= 0 && id < kVocabulary, "ids are in the vocabulary");
  const std::vector<int> tokens = tokenizer().tokenize(text, 77);
  vlpg::fuzz::check(tokens.size() == 77, "tokenize pads or cuts to the context length");
  vlpg::fuzz::check(tokens.front() == vlpg::ClipTokenizer::kStartOfText, "tokens start with SOT");
  return 0;
}
