#ifndef VLPG_TESTS_FUZZ_FUZZ_UTIL_H_
#define VLPG_TESTS_FUZZ_FUZZ_UTIL_H_

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "server/http/http_types.h"

// Helpers shared by the libFuzzer targets of tests/fuzz (docs/fuzzing.md).
namespace vlpg::fuzz {

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// A broken property: libFuzzer sees the abort as a crash and saves the input.
inline void check(bool ok, const char* property) {
  if (ok) return;
  std::fprintf(stderr, "fuzz property violated: %s\n", property);
  std::abort();
}

// Whether 'response' is what a client may receive: a known status and, for JSON, a body that
// parses (an error body as {"error": {"code", "message"}}).
bool well_formed(const server::http::HttpResponse& response);

// A folder of this process under the system's temporary folder, removed at exit, for the
// parsers that read files: each input is written to a file there and loaded back.
class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  // Writes 'bytes' to the file 'name' of the folder and returns its path.
  std::filesystem::path write(const std::string& name, std::string_view bytes) const;

 private:
  std::filesystem::path path_;
};

}  // namespace vlpg::fuzz

#endif  // VLPG_TESTS_FUZZ_FUZZ_UTIL_H_
