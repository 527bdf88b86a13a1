// The shipped default world (server/worlds/two_bedroom_house): what it holds, that its free
// space connects every room, that it regenerates byte for byte from house.json, and a picture.
// Regenerate it: VLPG_REGENERATE_DEFAULT_WORLD=1 server_default_world_test
//   --gtest_filter=DefaultWorldTest.RegeneratesIdenticallyFromTheSpec
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <set>
#include <sstream>

#include "core/map/map_io.h"
#include "core/sim/perturbation.h"
#include "core/sim/world_rasterizer.h"
#include "server/world/world_json.h"
#include "server/world/world_writer.h"

namespace vlpg::server {
namespace {

const std::filesystem::path kFolder =
    std::filesystem::path(VLPG_SOURCE_DIR) / "server/worlds/two_bedroom_house";
constexpr double kRobotRadius = 0.2;  // Metres, the clearance every room must be reached with.
// The evaluation's start pose: in the hallway, facing east, beside the Buddha statue (the paper's
// frontier baseline found the statue because it stood near the start).
const Pose2 kStart{1.5, 6.2, 0.0};

std::size_t index_of(const World& world, const std::string& name) {
  const auto it = std::find_if(world.objects.begin(), world.objects.end(),
                               [&](const WorldObject& o) { return o.name == name; });
  EXPECT_NE(it, world.objects.end()) << name;
  return static_cast<std::size_t>(it - world.objects.begin());
}

std::string read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::map<std::string, int> instances_per_category(const World& world) {
  std::map<std::string, int> count;
  for (const WorldObject& o : world.objects) count[o.category] += o.structural ? 0 : 1;
  std::erase_if(count, [](const auto& kv) { return kv.second == 0; });
  return count;
}

// Cells whose centre is at least 'radius_m' from every non-free cell.
std::vector<char> clear_cells(const OccupancyGrid& map, double radius_m) {
  const int r = static_cast<int>(std::ceil(radius_m / map.resolution()));
  std::vector<char> clear(map.data().size(), 1);
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      if (map.is_free({x, y})) continue;
      for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
          const CellIndex n{x + dx, y + dy};
          if (map.in_bounds(n) && std::hypot(dx, dy) * map.resolution() < radius_m) {
            clear[static_cast<std::size_t>(map.linear_index(n))] = 0;
          }
        }
      }
      clear[static_cast<std::size_t>(map.linear_index({x, y}))] = 0;
    }
  }
  return clear;
}

// The clear cells 8-connected to 'start' through clear cells.
std::vector<CellIndex> reachable(const OccupancyGrid& map, const Eigen::Vector2d& start,
                                 double radius_m) {
  std::vector<char> clear = clear_cells(map, radius_m);
  std::vector<CellIndex> out;
  const CellIndex s = *map.world_to_cell(start);
  if (!clear[static_cast<std::size_t>(map.linear_index(s))]) return out;
  std::deque<CellIndex> queue{s};
  clear[static_cast<std::size_t>(map.linear_index(s))] = 0;
  while (!queue.empty()) {
    const CellIndex c = queue.front();
    queue.pop_front();
    out.push_back(c);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const CellIndex n{c.x + dx, c.y + dy};
        if (!map.in_bounds(n) || !clear[static_cast<std::size_t>(map.linear_index(n))]) continue;
        clear[static_cast<std::size_t>(map.linear_index(n))] = 0;
        queue.push_back(n);
      }
    }
  }
  return out;
}

// Distance from 'p' to the convex polygon 'poly' (0 inside).
double distance_to_polygon(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& poly) {
  double best = std::numeric_limits<double>::infinity();
  bool inside = true;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[(i + 1) % poly.size()];
    const Eigen::Vector2d ab = b - a;
    const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + t * ab - p).norm());
    inside = inside && (ab.x() * (p - a).y() - ab.y() * (p - a).x()) >= 0.0;
  }
  return inside ? 0.0 : best;
}

TEST(DefaultWorldTest, HoldsThePaperObjectsAmongManyCategories) {
  const World world = load_world(kFolder);
  const auto count = instances_per_category(world);
  EXPECT_GE(count.size(), 25u);
  for (const std::string paper : {"bedside lamp", "cradle", "television", "beanbag", "oven",
                                  "dishwasher", "buddha statue", "bar stool", "coffee table"}) {
    EXPECT_TRUE(count.contains(paper)) << paper;
  }
  EXPECT_GE(count.at("bar stool"), 2);
  EXPECT_GE(count.at("bedside lamp"), 2);
  EXPECT_GE(count.at("chair"), 2);
  EXPECT_GE(count.at("plant"), 2);
  EXPECT_GE(count.at("floor lamp"), 2);
  // The map covers a house of at least 10 x 10 m.
  EXPECT_GE(world.map.width() * world.map.resolution(), 10.0);
  EXPECT_GE(world.map.height() * world.map.resolution(), 10.0);
  // High objects (the wall TV, above its cabinet) do not occupy the floor; low ones (bar
  // stools) do.
  for (const WorldObject& o : world.objects) {
    const CellIndex c = *world.map.world_to_cell(o.pose.translation());
    if (o.category == "television") {
      EXPECT_FALSE(occupies_floor(o, {})) << o.name;
      EXPECT_GE(o.z_min, 1.0) << o.name;
    }
    if (o.category == "bar stool") {
      EXPECT_TRUE(occupies_floor(o, {})) << o.name;
      EXPECT_TRUE(world.map.is_occupied(c)) << o.name;
    }
  }
  int free = 0;
  for (const std::int8_t v : world.map.data()) free += (v >= 0 && v < 50) ? 1 : 0;
  std::set<std::string> names;
  for (const WorldObject& o : world.objects) EXPECT_TRUE(names.insert(o.name).second) << o.name;
  std::cout << "default world: " << world.map.width() << " x " << world.map.height() << " cells, "
            << count.size() << " categories, "
            << std::count_if(world.objects.begin(), world.objects.end(),
                             [](const WorldObject& o) { return !o.structural; })
            << " non-structural objects, free area " << free * world.map.cell_area() << " m^2\n";
}

TEST(DefaultWorldTest, EveryFloorObjectIsReachableFromTheLivingRoom) {
  const World world = load_world(kFolder);
  const std::vector<CellIndex> cells = reachable(world.map, {3.3, 4.6}, kRobotRadius);
  ASSERT_FALSE(cells.empty());
  std::cout << "reachable with " << kRobotRadius
            << " m clearance: " << static_cast<double>(cells.size()) * world.map.cell_area()
            << " m^2\n";
  for (const WorldObject& o : world.objects) {
    if (o.structural || !occupies_floor(o, {})) continue;
    double nearest = std::numeric_limits<double>::infinity();
    for (const CellIndex c : cells) {
      nearest = std::min(nearest, distance_to_polygon(world.map.cell_center(c), o.footprint));
    }
    EXPECT_LE(nearest, kRobotRadius + 0.3) << o.name << " is not reachable";
  }
  // A pose in each room and the hallway is reachable.
  std::set<std::int32_t> reached;
  for (const CellIndex c : cells) reached.insert(world.map.linear_index(c));
  for (const Eigen::Vector2d& p : std::vector<Eigen::Vector2d>{
           {1.5, 6.2}, {8.0, 2.0}, {10.75, 2.0}, {3.0, 7.5}, {6.0, 8.6}, {9.0, 8.5}}) {
    EXPECT_TRUE(reached.contains(world.map.linear_index(*world.map.world_to_cell(p))))
        << p.transpose();
  }
}

TEST(DefaultWorldTest, TakesTheEvaluationPerturbations) {
  const World world = load_world(kFolder);
  EXPECT_NO_THROW(validate_start_pose(world.map, kStart, kRobotRadius));
  // A box on the line of sight from the dining room to the oven.
  const Eigen::Vector2d oven = world.objects[index_of(world, "oven_1")].pose.translation();
  const World occluded = place_occluder(world, {8.0, 2.0, 0.0}, oven, 0.8, {});
  EXPECT_EQ(occluded.objects.size(), world.objects.size() + 1);
  EXPECT_TRUE(occluded.map.is_occupied(
      *occluded.map.world_to_cell(occluded.objects.back().pose.translation())));
  // The beanbag moved 1 m east, then removed.
  const std::size_t beanbag = index_of(world, "beanbag_1");
  const World moved = displace_object(world, beanbag, {1.0, 0.0}, {});
  EXPECT_TRUE(moved.map.is_free(*moved.map.world_to_cell({0.7, 4.7})));
  EXPECT_TRUE(moved.map.is_occupied(*moved.map.world_to_cell({2.0, 4.7})));
  const World removed = remove_object(world, beanbag, {});
  EXPECT_TRUE(removed.map.is_free(*removed.map.world_to_cell({1.0, 4.7})));
  const Pose2 believed = add_localization_noise(kStart, {0.1, 0.05, 7}, 0);
  EXPECT_LT(distance(believed, kStart), 0.5);
}

TEST(DefaultWorldTest, RegeneratesIdenticallyFromTheSpec) {
  if (std::getenv("VLPG_REGENERATE_DEFAULT_WORLD") != nullptr) {
    generate_world(kFolder / "house.json", kFolder);
  }
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() /
      ("vlpg_default_world_" + std::to_string(std::random_device{}()));
  const World generated = generate_world(kFolder / "house.json", out);
  EXPECT_EQ(read_bytes(out / "objects.json"), read_bytes(kFolder / "objects.json"));
  EXPECT_EQ(read_bytes(out / "map.yaml"), read_bytes(kFolder / "map.yaml"));
  EXPECT_EQ(read_bytes(out / "map.pgm"), read_bytes(kFolder / "map.pgm"));
  const World shipped = load_world(kFolder);
  EXPECT_EQ(load_map_server_yaml(out / "map.yaml"), shipped.map);
  EXPECT_EQ(generated.map.data(), shipped.map.data());
  ASSERT_EQ(generated.objects.size(), shipped.objects.size());
  for (std::size_t i = 0; i < shipped.objects.size(); ++i) {
    EXPECT_EQ(generated.objects[i].name, shipped.objects[i].name);
    EXPECT_NEAR(generated.objects[i].pose.x, shipped.objects[i].pose.x, 1e-4);
  }
  std::filesystem::remove_all(out);
}

// Draws the map (unknown grey, free white, occupied black) 4 pixels per cell, with every
// object's footprint outlined (floor objects blue, raised ones orange, structural grey) and
// labelled, to the temp folder for a person to look at.
TEST(DefaultWorldTest, DrawsThePicture) {
  const World world = load_world(kFolder);
  const int scale = 4;
  const OccupancyGrid& map = world.map;
  cv::Mat image(map.height() * scale, map.width() * scale, CV_8UC3);
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      const std::int8_t v = map.value({x, y});
      const cv::Scalar colour = v < 0 ? cv::Scalar(160, 160, 160)
                                      : (v >= 50 ? cv::Scalar(0, 0, 0) : cv::Scalar(255, 255, 255));
      cv::rectangle(image, cv::Rect(x * scale, (map.height() - 1 - y) * scale, scale, scale),
                    colour, cv::FILLED);
    }
  }
  auto pixel = [&](const Eigen::Vector2d& p) {
    const Eigen::Vector2d g = map.world_to_grid(p) * scale;
    return cv::Point(static_cast<int>(std::lround(g.x())),
                     map.height() * scale - static_cast<int>(std::lround(g.y())));
  };
  for (const WorldObject& o : world.objects) {
    const cv::Scalar colour = o.structural            ? cv::Scalar(120, 120, 120)
                              : occupies_floor(o, {}) ? cv::Scalar(200, 80, 0)
                                                      : cv::Scalar(0, 140, 255);
    std::vector<cv::Point> corners;
    for (const Eigen::Vector2d& p : o.footprint) corners.push_back(pixel(p));
    cv::polylines(image, corners, true, colour, 1, cv::LINE_AA);
    if (o.structural) continue;
    int baseline = 0;
    const cv::Size text = cv::getTextSize(o.category, cv::FONT_HERSHEY_PLAIN, 0.7, 1, &baseline);
    cv::putText(image, o.category,
                pixel(o.pose.translation()) + cv::Point(-text.width / 2, text.height / 2),
                cv::FONT_HERSHEY_PLAIN, 0.7, colour, 1, cv::LINE_AA);
  }
  const std::filesystem::path png =
      std::filesystem::temp_directory_path() / "vlpg_default_world.png";
  ASSERT_TRUE(cv::imwrite(png.string(), image));
  std::cout << "wrote " << png << "\n";
}

}  // namespace
}  // namespace vlpg::server
