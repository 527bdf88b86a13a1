#ifndef VLPG_TESTS_CORE_SURVEYED_HOUSE_H_
#define VLPG_TESTS_CORE_SURVEYED_HOUSE_H_

#include <cstdint>
#include <functional>
#include <vector>

#include "core/geometry/camera_model.h"
#include "core/geometry/pose2.h"
#include "core/graph/pose_graph.h"
#include "core/sim/column_camera.h"
#include "core/sim/lattice_survey.h"
#include "core/sim/sim_encoder.h"
#include "core/sim/world.h"
#include "server/world/world_json.h"

namespace vlpg::testing {

// The shipped two-bedroom house with a VLPG from a lattice survey (fast, no robot): the closed
// loop tests' world. Build once per suite; it is not copyable.
struct SurveyedHouse {
  static constexpr Pose2 kStart{1.5, 6.2, 0.0};  // The default world's evaluation start.

  World world = server::load_world(VLPG_SOURCE_DIR "/server/worlds/two_bedroom_house");
  SimEncoder encoder{world.objects, SimEncoderOptions{}};
  PoseGraph graph{[this] {
    PoseGraphOptions o;
    o.encoder_id = encoder.id();
    o.dim = encoder.dim();
    return o;
  }()};

  // Which survey views the graph keeps (all when empty): a graph that missed part of the house.
  using ViewFilter = std::function<bool(const World&, const Pose2&, const CameraView&)>;

  explicit SurveyedHouse(const ViewFilter& keep = {}) {
    const ColumnCamera camera(world, CameraOptions{});
    std::uint64_t k = 0;
    for (const Pose2& p : lattice_survey(world.map, {})) {
      const CameraView view = camera.render_view(p);
      if (keep && !keep(world, p, view)) continue;
      const std::vector<float> e = encoder.encode_view(view, world, ++k);
      graph.insert_if_novel({static_cast<double>(k), p, e});
    }
  }
};

}  // namespace vlpg::testing

#endif  // VLPG_TESTS_CORE_SURVEYED_HOUSE_H_
