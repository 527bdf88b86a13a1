// The safetensors reader (core/perception/clip/safetensors): the CLIP weights a user supplies.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <numeric>

#include "core/perception/clip/safetensors.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const vlpg::TensorMap tensors =
        vlpg::parse_safetensors(vlpg::fuzz::as_text(data, size), "fuzz");
    for (const auto& [name, tensor] : tensors.tensors()) {
      const std::int64_t count = std::accumulate(tensor.shape.begin(), tensor.shape.end(),
                                                 std::int64_t{1}, std::multiplies<>());
      vlpg::fuzz::check(count >= 0 && static_cast<std::size_t>(count) == tensor.values.size(),
                        "a tensor holds as many values as its shape says");
    }
  } catch (const vlpg::SafetensorsError&) {
  }
  return 0;
}
