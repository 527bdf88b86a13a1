// World geometry specs (server/world/world_spec_json: server/worlds/<name>/house.json).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <set>
#include <string>

#include "server/world/world_spec_json.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const vlpg::fuzz::ScratchDir scratch;
  try {
    const vlpg::WorldGeometry geometry = vlpg::server::load_world_geometry(
        scratch.write("house.json", vlpg::fuzz::as_text(data, size)));
    for (const vlpg::WallSegment& w : geometry.walls) {
      vlpg::fuzz::check(w.from != w.to && w.thickness_m > 0.0 && w.height_m > 0.0,
                        "walls have a length, a thickness and a height");
    }
    std::set<std::string> names;
    for (const vlpg::ObjectBox& b : geometry.objects) {
      vlpg::fuzz::check(names.insert(b.name).second, "object names are unique");
      vlpg::fuzz::check(b.width_m > 0.0 && b.depth_m > 0.0 && b.z_min <= b.z_max,
                        "boxes have positive sizes");
      vlpg::fuzz::check(std::isfinite(b.pose.theta), "yaw is finite");
    }
  } catch (const vlpg::server::WorldFileError&) {
  }
  return 0;
}
