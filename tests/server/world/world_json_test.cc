#include "server/world/world_json.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

namespace vlpg::server {
namespace {

const std::string kHouse = std::string(VLPG_SHARED_DIR) + "/worlds/aws_small_house";

TEST(WorldJsonTest, LoadsTheAwsSmallHouse) {
  const World world = load_world(kHouse);
  EXPECT_EQ(world.map.width(), 500);
  ASSERT_EQ(world.objects.size(), 87u);
  const auto fridge =
      std::find_if(world.objects.begin(), world.objects.end(),
                   [](const WorldObject& o) { return o.category == "refrigerator"; });
  ASSERT_NE(fridge, world.objects.end());
  EXPECT_EQ(fridge->aliases, std::vector<std::string>{"fridge"});
  EXPECT_EQ(fridge->footprint.size(), 4u);
  EXPECT_FALSE(fridge->structural);
  EXPECT_LT(fridge->z_min, fridge->z_max);
}

class WorldJsonErrorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = std::filesystem::temp_directory_path() /
            ("vlpg_world_" + std::to_string(std::random_device{}()) + ".json");
  }
  void TearDown() override { std::filesystem::remove(path_); }
  std::string field_of(const std::string& text) {
    std::ofstream(path_) << text;
    try {
      load_world_objects(path_);
    } catch (const WorldFileError& e) {
      EXPECT_EQ(e.file(), path_);
      return e.field();
    }
    return "(no error)";
  }
  std::filesystem::path path_;
};

TEST_F(WorldJsonErrorTest, NamesTheFieldAtFault) {
  const std::string ok_object =
      R"({"name": "a", "category": "vase", "pose": {"x": 0, "y": 0, "yaw": 0},
          "footprint": [[0, 0], [1, 0], [1, 1]], "z_min": 0, "z_max": 1})";
  EXPECT_EQ(field_of(R"({"objects": [)" + ok_object + "]}"), "(no error)");
  EXPECT_EQ(field_of("{"), "(file)");
  EXPECT_EQ(field_of(R"({"things": []})"), "objects");
  EXPECT_EQ(field_of(R"({"objects": [{"name": "a"}]})"), "objects[0].category");
  std::string bad = ok_object;
  bad.replace(bad.find(R"("x": 0)"), 6, R"("x": "0")");
  EXPECT_EQ(field_of(R"({"objects": [)" + ok_object + "," + bad + "]}"), "objects[1].pose.x");
  bad = ok_object;
  bad.replace(bad.find("[[0, 0], [1, 0], [1, 1]]"), 24, "[[0, 0]]");
  EXPECT_EQ(field_of(R"({"objects": [)" + bad + "]}"), "objects[0].footprint");
  bad = ok_object;
  bad.replace(bad.find(R"("z_max": 1)"), 10, R"("z_max": -1)");
  EXPECT_EQ(field_of(R"({"objects": [)" + bad + "]}"), "objects[0].z_max");
}

}  // namespace
}  // namespace vlpg::server
