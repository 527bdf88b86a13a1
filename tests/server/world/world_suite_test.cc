#include "server/world/world_suite.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>

#include "core/sim/floorplan_generator.h"
#include "core/sim/object_match.h"
#include "core/sim/world_rasterizer.h"
#include "server/world/world_json.h"
#include "server/world/world_spec_json.h"
#include "server/world/world_spec_writer.h"
#include "server/world/world_writer.h"

namespace vlpg::server {
namespace {

class WorldSuiteTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("vlpg_suite_" + std::to_string(std::random_device{}()));
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(WorldSuiteTest, TheSpecRoundTripsThroughWorldGenerate) {
  const Floorplan plan = generate_floorplan(1002, "gen_1002");
  std::filesystem::create_directories(dir_);
  const std::filesystem::path spec = dir_ / "house.json";
  std::ofstream(spec) << floorplan_spec_json(plan, "test");
  const WorldGeometry read = load_world_geometry(spec);
  ASSERT_EQ(read.walls.size(), plan.geometry.walls.size());
  ASSERT_EQ(read.objects.size(), plan.geometry.objects.size());
  for (std::size_t i = 0; i < read.objects.size(); ++i) {
    const ObjectBox& a = read.objects[i];
    const ObjectBox& b = plan.geometry.objects[i];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.category, b.category);
    EXPECT_EQ(a.aliases, b.aliases);
    EXPECT_NEAR(a.pose.x, b.pose.x, 1e-4);
    EXPECT_NEAR(a.pose.y, b.pose.y, 1e-4);
    EXPECT_NEAR(a.width_m, b.width_m, 1e-4);
    EXPECT_NEAR(a.z_max, b.z_max, 1e-4);
  }
  // `vlpg-nav world generate` makes the same map the generator checked reachability on.
  const World generated = generate_world(spec, dir_ / "world");
  const World direct = rasterize_world(plan.geometry, {});
  EXPECT_EQ(generated.map.width(), direct.map.width());
  EXPECT_EQ(generated.map.height(), direct.map.height());
  int differing = 0;
  for (std::size_t i = 0; i < generated.map.data().size(); ++i) {
    differing += generated.map.data()[i] != direct.map.data()[i] ? 1 : 0;
  }
  EXPECT_LE(differing, 20) << "cells on box edges may flip by the 0.1 mm rounding";
  EXPECT_EQ(load_world(dir_ / "world").objects.size(), generated.objects.size());
}

TEST_F(WorldSuiteTest, GeneratesBothSplitsWithFindableQueries) {
  std::ostringstream progress;
  const std::vector<SuiteWorld> made = generate_suite(999, 1000, dir_, {}, progress);
  ASSERT_EQ(made.size(), 2u);
  EXPECT_FALSE(made[0].held_out);
  EXPECT_TRUE(made[1].held_out);
  EXPECT_EQ(made[1].name, "gen_1000");
  for (const SuiteWorld& w : made) {
    const World world = load_world(dir_ / w.name);
    EXPECT_TRUE(std::filesystem::exists(dir_ / w.name / "house.json"));
    EXPECT_EQ(w.queries.size(), 8u);
    std::set<std::string> heights;
    for (const SuiteQuery& q : w.queries) {
      EXPECT_FALSE(objects_named_by(world.objects, q.object).empty()) << q.object;
      EXPECT_NE(q.object, "box");
      heights.insert(q.height_class);
    }
    EXPECT_GE(heights.size(), 2u) << "queries spread over height classes";
  }
  // A second run adds to suite.json; reading it back gives every world.
  generate_suite(1001, 1001, dir_, {}, progress);
  const std::vector<SuiteWorld> all = load_suite(dir_);
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[0].name, "gen_0999");
  EXPECT_EQ(all[2].queries.size(), 8u);
  EXPECT_EQ(all[1].start, made[1].start);
  EXPECT_NE(progress.str().find("gen_1001 (held-out)"), std::string::npos);
}

TEST_F(WorldSuiteTest, SameSeedSameFiles) {
  std::ostringstream progress;
  generate_suite(1003, 1003, dir_ / "a", {}, progress);
  generate_suite(1003, 1003, dir_ / "b", {}, progress);
  const auto read = [](const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  for (const char* file : {"house.json", "map.pgm", "objects.json"}) {
    EXPECT_EQ(read(dir_ / "a" / "gen_1003" / file), read(dir_ / "b" / "gen_1003" / file)) << file;
  }
  EXPECT_EQ(read(dir_ / "a" / "suite.json"), read(dir_ / "b" / "suite.json"));
}

TEST_F(WorldSuiteTest, RejectsASeedRangeBackwards) {
  std::ostringstream progress;
  EXPECT_THROW(generate_suite(5, 4, dir_, {}, progress), std::invalid_argument);
}

}  // namespace
}  // namespace vlpg::server
