#include "server/world/world_spec_json.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

namespace vlpg::server {
namespace {

const std::filesystem::path kRepo = std::filesystem::path(VLPG_SOURCE_DIR);

class WorldSpecJsonTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = std::filesystem::temp_directory_path() /
            ("vlpg_spec_" + std::to_string(std::random_device{}()) + ".json");
  }
  void TearDown() override { std::filesystem::remove(path_); }

  WorldGeometry load(const std::string& text) {
    std::ofstream(path_) << text;
    return load_world_geometry(path_);
  }
  std::string field_of(const std::string& text) {
    try {
      load(text);
    } catch (const WorldFileError& e) {
      EXPECT_EQ(e.file(), path_);
      return e.field();
    }
    return "(no error)";
  }
  // A spec with one wall and the object 'object' in one room.
  static std::string spec(const std::string& object, const std::string& wall = kWall) {
    return R"({"name": "w", "walls": [)" + wall + R"(], "rooms": [{"room": "r", "objects": [)" +
           object + "]}]}";
  }
  static constexpr const char* kWall = R"({"from": [0, 0], "to": [2, 0], "thickness": 0.2})";
  static constexpr const char* kStool =
      R"({"category": "bar stool", "pose": {"x": 1, "y": 2, "yaw_deg": 90}, "size": [0.4, 0.5],
          "z_min": 0, "z_max": 0.7})";

  std::filesystem::path path_;
};

TEST_F(WorldSpecJsonTest, ReadsWallsAndObjectsWithDefaults) {
  const WorldGeometry g = load(spec(std::string(kStool) + "," + kStool));
  EXPECT_EQ(g.name, "w");
  ASSERT_EQ(g.walls.size(), 1u);
  EXPECT_DOUBLE_EQ(g.walls[0].to.x(), 2.0);
  EXPECT_DOUBLE_EQ(g.walls[0].thickness_m, 0.2);
  EXPECT_DOUBLE_EQ(g.walls[0].height_m, 2.5);
  ASSERT_EQ(g.objects.size(), 2u);
  EXPECT_EQ(g.objects[0].name, "bar_stool_1");
  EXPECT_EQ(g.objects[1].name, "bar_stool_2");
  EXPECT_EQ(g.objects[0].category, "bar stool");
  EXPECT_FALSE(g.objects[0].structural);
  EXPECT_NEAR(g.objects[0].pose.theta, 1.5707963267948966, 1e-12);
  EXPECT_DOUBLE_EQ(g.objects[0].width_m, 0.4);
  EXPECT_DOUBLE_EQ(g.objects[0].depth_m, 0.5);
  EXPECT_DOUBLE_EQ(g.objects[0].z_max, 0.7);
}

TEST_F(WorldSpecJsonTest, ReadsTheShippedHouse) {
  const WorldGeometry g = load_world_geometry(kRepo / "server/worlds/two_bedroom_house/house.json");
  EXPECT_EQ(g.name, "two_bedroom_house");
  EXPECT_GE(g.walls.size(), 4u);
  EXPECT_GE(g.objects.size(), 50u);
}

TEST_F(WorldSpecJsonTest, NamesTheFieldAtFault) {
  const std::string stool = kStool;
  EXPECT_EQ(field_of(spec(stool)), "(no error)");
  EXPECT_EQ(field_of("{"), "(file)");
  EXPECT_EQ(field_of(R"({"walls": [], "rooms": []})"), "name");
  EXPECT_EQ(field_of(R"({"name": "w", "walls": [], "rooms": [], "colour": 1})"), "colour");
  EXPECT_EQ(field_of(spec(stool, R"({"from": [0], "to": [1, 0]})")), "walls[0].from");
  EXPECT_EQ(field_of(spec(stool, R"({"from": [0, 0], "to": [0, 0]})")), "walls[0].to");
  EXPECT_EQ(field_of(spec(stool, R"({"from": [0, 0], "to": [1, 0], "thickness": -1})")),
            "walls[0].thickness");
  auto with = [&](const std::string& from, const std::string& to) {
    std::string s = stool;
    s.replace(s.find(from), from.size(), to);
    return spec(s);
  };
  EXPECT_EQ(field_of(with(R"("category": "bar stool",)", "")), "rooms[0].objects[0].category");
  EXPECT_EQ(field_of(with(R"("x": 1)", R"("x": "1")")), "rooms[0].objects[0].pose.x");
  EXPECT_EQ(field_of(with(R"("yaw_deg": 90)", R"("yaw": 90)")), "rooms[0].objects[0].pose.yaw");
  EXPECT_EQ(field_of(with("[0.4, 0.5]", "[0.4, 0]")), "rooms[0].objects[0].size");
  EXPECT_EQ(field_of(with(R"("z_max": 0.7)", R"("z_max": -1)")), "rooms[0].objects[0].z_max");
  EXPECT_EQ(field_of(with(R"("z_min": 0,)", R"("z_min": 0, "colour": "red",)")),
            "rooms[0].objects[0].colour");
  EXPECT_EQ(field_of(with(R"("z_min": 0,)", R"("z_min": 0, "structural": 1,)")),
            "rooms[0].objects[0].structural");
  std::string named = stool;
  named.replace(named.find(R"("category")"), 10, R"("name": "a", "category")");
  EXPECT_EQ(field_of(spec(named + "," + named)), "rooms[0].objects[1].name");
}

}  // namespace
}  // namespace vlpg::server
