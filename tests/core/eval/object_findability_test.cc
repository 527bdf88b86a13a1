#include "core/eval/object_findability.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/eval/ground_truth.h"
#include "core/geometry/angle.h"
#include "core/sim/reachable_cells.h"
#include "tests/core/sim/closet_room.h"

namespace vlpg {
namespace {

using testing::closet_room;
constexpr auto box = testing::square_box;

struct Fixture {
  World world;
  ColumnCamera camera;
  std::vector<std::uint8_t> reachable;
  explicit Fixture(std::vector<ObjectBox> objects)
      : world(closet_room(std::move(objects))),
        camera(world, CameraOptions{}),
        reachable(reachable_cells(world.map, {1.0, 1.0, 0.0}, 0.2)) {}
};

TEST(ObjectFindabilityTest, AnObjectInTheOpenHasAViewingPoseFacingIt) {
  const Fixture f({box("chair", 3.0, 2.0, 0.5, 0.0, 0.9)});
  const auto pose = viewing_pose(f.world, f.camera, 0, f.reachable);
  ASSERT_TRUE(pose.has_value());
  const GroundTruthScore score = score_end_pose(f.world, f.camera, *pose, "chair");
  EXPECT_TRUE(score.success);
  EXPECT_LT(score.angular_error_deg, 1.0);
  EXPECT_FALSE(unfindable_reason(f.world, f.camera, "chair", f.reachable).has_value());
}

TEST(ObjectFindabilityTest, AnObjectInAClosedClosetIsUnfindable) {
  const Fixture f({box("vacuum cleaner", 5.5, 3.5, 0.3, 0.0, 1.1)});
  EXPECT_FALSE(viewing_pose(f.world, f.camera, 0, f.reachable).has_value());
  const auto reason = unfindable_reason(f.world, f.camera, "vacuum cleaner", f.reachable);
  ASSERT_TRUE(reason.has_value());
  EXPECT_NE(reason->find("no reachable pose within 4 m"), std::string::npos) << *reason;
}

TEST(ObjectFindabilityTest, AFlatObjectOnATableAboveTheCameraIsUnfindable) {
  // A 1 cm tray at the back of a 0.9 m counter: within 4 m every sight line from 0.6 m that
  // clears the counter's front edge passes above it (it would show from 7.5 m on).
  const Fixture f({box("counter", 3.0, 0.4, 0.6, 0.0, 0.9),
                   box("cutting board", 3.0, 0.3, 0.3, 0.9, 0.91),
                   box("kettle", 3.0, 0.55, 0.2, 0.9, 1.15)});
  EXPECT_TRUE(unfindable_reason(f.world, f.camera, "cutting board", f.reachable).has_value());
  EXPECT_FALSE(unfindable_reason(f.world, f.camera, "kettle", f.reachable).has_value());
}

TEST(ObjectFindabilityTest, AnObjectAboveTheVerticalFieldOfViewIsUnfindable) {
  // The 73.7 deg vertical FOV at 0.6 m sees up to 0.6 + 0.75 d; the room allows d < 4 m.
  const Fixture f({box("smoke detector", 3.0, 2.0, 0.15, 3.7, 3.75)});
  EXPECT_TRUE(unfindable_reason(f.world, f.camera, "smoke detector", f.reachable).has_value());
}

TEST(ObjectFindabilityTest, AnUnknownPhraseHasNoInstance) {
  const Fixture f({box("chair", 3.0, 2.0, 0.5, 0.0, 0.9)});
  EXPECT_EQ(unfindable_reason(f.world, f.camera, "piano", f.reachable),
            "the world holds no instance of it");
}

TEST(ObjectFindabilityTest, RejectsOptionsOutOfRange) {
  const Fixture f({box("chair", 3.0, 2.0, 0.5, 0.0, 0.9)});
  FindabilityOptions bad;
  bad.bearings = 0;
  EXPECT_THROW(viewing_pose(f.world, f.camera, 0, f.reachable, bad), std::invalid_argument);
}

}  // namespace
}  // namespace vlpg
