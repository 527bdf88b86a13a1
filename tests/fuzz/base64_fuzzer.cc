// base64 (server/http/base64): map data, robot camera frames and node JPEGs arrive as base64.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "server/http/base64.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using vlpg::server::http::base64_decode;
  using vlpg::server::http::base64_encode;
  const std::string_view bytes = vlpg::fuzz::as_text(data, size);
  // Any bytes survive the round trip.
  const std::optional<std::string> round_trip = base64_decode(base64_encode(bytes));
  vlpg::fuzz::check(round_trip && *round_trip == bytes, "decode(encode(bytes)) == bytes");
  // The decoder accepts canonical text only, so what it accepts encodes back to the same text.
  if (const std::optional<std::string> decoded = base64_decode(bytes)) {
    vlpg::fuzz::check(base64_encode(*decoded) == bytes, "encode(decode(text)) == text");
  }
  return 0;
}
