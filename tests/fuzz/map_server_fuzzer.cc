// map_server maps (core/map/map_io): the YAML and its PGM, as `vlpg-nav` loads world maps.
// Input: the YAML, then "\n--- pgm ---\n", then the PGM bytes (written as map.pgm); without the
// separator the whole input is the YAML. Image names with a '/' or '\' are skipped so that a
// YAML cannot make the target read files outside its scratch folder (devices, the corpus).
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/map/map_io.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const vlpg::fuzz::ScratchDir scratch;
  constexpr std::string_view kSeparator = "\n--- pgm ---\n";
  const std::string_view input = vlpg::fuzz::as_text(data, size);
  const std::size_t split = input.find(kSeparator);
  const std::string_view yaml = input.substr(0, split);
  if (yaml.find_first_of("/\\") != std::string_view::npos) return 0;
  const std::string_view pgm = split == std::string_view::npos
                                   ? std::string_view()
                                   : input.substr(split + kSeparator.size());
  scratch.write("map.pgm", pgm);
  try {
    const vlpg::OccupancyGrid grid = vlpg::load_map_server_yaml(scratch.write("map.yaml", yaml));
    // A loaded map is saved and loaded back unchanged (trinary cells only round-trip exactly).
    vlpg::save_map_server_yaml(grid, scratch.path() / "saved.yaml");
    const vlpg::OccupancyGrid again = vlpg::load_map_server_yaml(scratch.path() / "saved.yaml");
    vlpg::fuzz::check(again.width() == grid.width() && again.height() == grid.height() &&
                          again.resolution() == grid.resolution(),
                      "a saved map loads back with its size and resolution");
  } catch (const vlpg::MapIoError&) {
  }
  return 0;
}
