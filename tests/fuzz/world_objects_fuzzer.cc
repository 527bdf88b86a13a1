// World object lists (server/world/world_json: a world folder's objects.json).
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "server/world/world_json.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const vlpg::fuzz::ScratchDir scratch;
  try {
    const auto objects = vlpg::server::load_world_objects(
        scratch.write("objects.json", vlpg::fuzz::as_text(data, size)));
    for (const vlpg::WorldObject& o : objects) {
      vlpg::fuzz::check(!o.name.empty() && !o.category.empty(), "objects have names");
      vlpg::fuzz::check(o.footprint.size() >= 3, "footprints have 3 corners or more");
      vlpg::fuzz::check(o.z_min <= o.z_max, "z_min <= z_max");
      for (const auto& corner : o.footprint) {
        vlpg::fuzz::check(std::isfinite(corner.x()) && std::isfinite(corner.y()),
                          "footprint corners are finite");
      }
    }
  } catch (const vlpg::server::WorldFileError&) {
  }
  return 0;
}
