#include "core/map/map_io.h"

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "core/geometry/angle.h"

namespace vlpg {
namespace {

namespace fs = std::filesystem;

const fs::path kHouseYaml = fs::path(VLPG_SHARED_DIR) / "worlds/aws_small_house/map.yaml";
const fs::path kHousePgm = fs::path(VLPG_SHARED_DIR) / "worlds/aws_small_house/map.pgm";

// An independent reader for the P5 house map: header tokens, '#' comments, then the raster.
struct RawPgm {
  int width = 0;
  int height = 0;
  std::vector<unsigned char> pixels;
};

RawPgm read_raw_pgm(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string magic;
  in >> magic;
  EXPECT_EQ(magic, "P5");
  std::array<int, 3> header{};
  for (int& value : header) {
    in >> std::ws;
    while (in.peek() == '#') {
      std::string comment;
      std::getline(in, comment);
      in >> std::ws;
    }
    in >> value;
  }
  in.get();
  RawPgm pgm{header[0], header[1], {}};
  EXPECT_EQ(header[2], 255);
  pgm.pixels.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return pgm;
}

// map_server trinary classification of a byte, thresholds of the house YAML.
std::int8_t classify(unsigned char v) {
  const double p = (255.0 - v) / 255.0;
  if (p > 0.65) return 100;
  if (p < 0.196) return 0;
  return -1;
}

constexpr char kValidYaml[] =
    "image: small.pgm\nresolution: 0.1\norigin: [1.0, -2.0, 0.5]\nnegate: 0\n"
    "occupied_thresh: 0.65\nfree_thresh: 0.196\n";

class MapIoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("vlpg_map_io_" + std::string(info->name()) + "_" +
            std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return dir_ / name;
  }

  // A 3 x 2 P2 image: top row 0 128 255, bottom row 255 205 254.
  fs::path write_small_pgm() const {
    return write("small.pgm", "P2\n# tiny\n3 2\n255\n0 128 255\n255 205 254\n");
  }

  fs::path write_yaml(const std::string& body) const { return write("map.yaml", body); }

  // kValidYaml with 'from' replaced by 'to', written.
  fs::path with_yaml(const std::string& from, const std::string& to) const {
    std::string yaml = kValidYaml;
    yaml.replace(yaml.find(from), from.size(), to);
    return write_yaml(yaml);
  }

  fs::path dir_;
};

TEST_F(MapIoTest, LoadsTheHouseMapExactly) {
  const OccupancyGrid grid = load_map_server_yaml(kHouseYaml);
  EXPECT_EQ(grid.width(), 500);
  EXPECT_EQ(grid.height(), 500);
  EXPECT_DOUBLE_EQ(grid.resolution(), 0.05);
  EXPECT_EQ(grid.origin(), (Pose2{-12.5, -12.5, 0.0}));

  const RawPgm pgm = read_raw_pgm(kHousePgm);
  ASSERT_EQ(pgm.pixels.size(), 500u * 500u);
  std::array<int, 3> expected{};  // Occupied, free, unknown.
  for (unsigned char v : pgm.pixels) ++expected[classify(v) == 100 ? 0 : classify(v) == 0 ? 1 : 2];
  std::array<int, 3> actual{};
  for (std::int8_t v : grid.data()) ++actual[v == 100 ? 0 : v == 0 ? 1 : 2];
  EXPECT_EQ(actual, expected);
  EXPECT_GT(expected[0], 1000);  // The map really has walls, floor and unknown outside.
  EXPECT_GT(expected[1], 10000);
  EXPECT_GT(expected[2], 1000);
  // Cell by cell: PGM row 0 is the top of the map.
  for (int row = 0; row < 500; ++row) {
    for (int x = 0; x < 500; ++x) {
      ASSERT_EQ(grid.value({x, 499 - row}),
                classify(pgm.pixels[static_cast<std::size_t>(row * 500 + x)]))
          << x << ", " << row;
    }
  }
}

TEST_F(MapIoTest, SaveThenLoadRoundTripsTheHouse) {
  const OccupancyGrid house = load_map_server_yaml(kHouseYaml);
  const fs::path yaml = dir_ / "saved.yaml";
  save_map_server_yaml(house, yaml);
  EXPECT_TRUE(fs::exists(dir_ / "saved.pgm"));
  EXPECT_EQ(load_map_server_yaml(yaml), house);
}

TEST_F(MapIoTest, SaveUsesMapSaverPixelsAndKeepsOddGeometry) {
  const Pose2 origin{0.123456789, -7.25, deg_to_rad(30.0)};
  OccupancyGrid grid(3, 2, 0.037, origin, {0, 100, -1, 10, 70, 40});
  save_map_server_yaml(grid, dir_ / "odd.yaml");
  const RawPgm pgm = read_raw_pgm(dir_ / "odd.pgm");
  // Top row first: cells (x, 1) then (x, 0).
  EXPECT_EQ(pgm.pixels, (std::vector<unsigned char>{254, 0, 205, 254, 0, 205}));
  const OccupancyGrid loaded = load_map_server_yaml(dir_ / "odd.yaml");
  EXPECT_EQ(loaded.origin(), origin);
  EXPECT_EQ(loaded.resolution(), 0.037);
  EXPECT_EQ(loaded.data(), (std::vector<std::int8_t>{0, 100, -1, 0, 100, -1}));
}

TEST_F(MapIoTest, ReadsP2CommentsQuotesAndFlipsRows) {
  write_small_pgm();
  const OccupancyGrid grid = load_map_server_yaml(write_yaml(
      "# a comment line\nimage: \"small.pgm\"  # trailing comment\nresolution: 0.1\n"
      "origin: [ 1.0 , -2.0,0.5 ]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"));
  EXPECT_EQ(grid.origin(), (Pose2{1.0, -2.0, 0.5}));
  // Bottom row (y = 0) is the PGM's last row: 255 free, 205 unknown, 254 free.
  EXPECT_EQ(grid.data(), (std::vector<std::int8_t>{0, -1, 0, 100, -1, 0}));
}

TEST_F(MapIoTest, NegateInvertsTheShades) {
  write_small_pgm();
  std::string yaml = kValidYaml;
  yaml.replace(yaml.find("negate: 0"), 9, "negate: 1");
  const OccupancyGrid grid = load_map_server_yaml(write_yaml(yaml));
  // p = v / 255: 255 occupied, 205 (0.80) occupied, 254 occupied, 0 free, 128 (0.50) unknown.
  EXPECT_EQ(grid.data(), (std::vector<std::int8_t>{100, 100, 100, 0, -1, 100}));
}

TEST_F(MapIoTest, ScaleAndRawModes) {
  write_small_pgm();
  const OccupancyGrid scale =
      load_map_server_yaml(write_yaml(std::string(kValidYaml) + "mode: scale\n"));
  // 128: p = 127/255 = 0.498, (0.498 - 0.196) / (0.65 - 0.196) * 100 = 66.5 -> 67.
  // 205: p = 0.196078 just above free_thresh -> 0.
  EXPECT_EQ(scale.data(), (std::vector<std::int8_t>{0, 0, 0, 100, 67, 0}));

  write("raw.pgm", "P2\n2 2\n255\n0 100\n255 42\n");
  std::string yaml = kValidYaml;
  yaml.replace(yaml.find("small.pgm"), 9, "raw.pgm");
  const OccupancyGrid raw = load_map_server_yaml(write_yaml(yaml + "mode: raw\n"));
  EXPECT_EQ(raw.data(), (std::vector<std::int8_t>{-1, 42, 0, 100}));
  write("raw.pgm", "P2\n2 1\n255\n0 101\n");
  EXPECT_THROW(load_map_server_yaml(write_yaml(yaml + "mode: raw\n")), MapIoError);
}

// Expects loading 'yaml' to fail with a MapIoError for 'field' whose message contains 'needle'.
void expect_error(const fs::path& yaml, const std::string& field, const std::string& needle) {
  try {
    load_map_server_yaml(yaml);
    FAIL() << "expected MapIoError for " << field;
  } catch (const MapIoError& e) {
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST_F(MapIoTest, MissingFieldsAreNamed) {
  write_small_pgm();
  for (const std::string key :
       {"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh"}) {
    std::string yaml = kValidYaml;
    const auto begin = yaml.find(key + ":");
    yaml.erase(begin, yaml.find('\n', begin) - begin + 1);
    const fs::path path = write_yaml(yaml);
    expect_error(path, key, key);
    try {
      load_map_server_yaml(path);
    } catch (const MapIoError& e) {
      EXPECT_EQ(e.file(), path);
    }
  }
}

TEST_F(MapIoTest, BadValuesAreNamed) {
  write_small_pgm();
  expect_error(with_yaml("resolution: 0.1", "resolution: 0.1abc"), "resolution", "0.1abc");
  expect_error(with_yaml("resolution: 0.1", "resolution: -0.1"), "resolution", "positive");
  expect_error(with_yaml("resolution: 0.1", "resolution: nan"), "resolution", "nan");
  expect_error(with_yaml("[1.0, -2.0, 0.5]", "[1.0, -2.0]"), "origin", "expected 3");
  expect_error(with_yaml("[1.0, -2.0, 0.5]", "[1.0, x, 0.5]"), "origin", "x");
  expect_error(with_yaml("[1.0, -2.0, 0.5]", "1.0, -2.0, 0.5"), "origin", "list");
  expect_error(with_yaml("negate: 0", "negate: 2"), "negate", "2");
  expect_error(with_yaml("free_thresh: 0.196", "free_thresh: 0.9"), "free_thresh", "0.9");
  expect_error(with_yaml("occupied_thresh: 0.65", "occupied_thresh: 1.5"), "occupied_thresh",
               "1.5");
  expect_error(write_yaml(std::string(kValidYaml) + "mode: fuzzy\n"), "mode", "fuzzy");
  expect_error(write_yaml(std::string(kValidYaml) + "colour: red\n"), "colour", "unknown");
  expect_error(write_yaml(std::string(kValidYaml) + "negate: 1\n"), "negate", "twice");
  expect_error(write_yaml(std::string(kValidYaml) + "just text\n"), "", "line 7");
}

TEST_F(MapIoTest, ImplausibleGeometryIsRefusedWithTheAcceptedRange) {
  write_small_pgm();
  expect_error(with_yaml("resolution: 0.1", "resolution: 1e-300"), "resolution", "[0.001, 10]");
  expect_error(with_yaml("resolution: 0.1", "resolution: 5e-324"), "resolution", "accepted");
  expect_error(with_yaml("resolution: 0.1", "resolution: 1e300"), "resolution", "accepted");
  expect_error(with_yaml("[1.0, -2.0, 0.5]", "[1e300, -2.0, 0.5]"), "origin", "origin.x 1e+300");
  expect_error(with_yaml("[1.0, -2.0, 0.5]", "[1.0, -2.0, 1e10]"), "origin", "origin.theta");
  const fs::path yaml = write_yaml(kValidYaml);
  write("small.pgm", "P5\n20000 1\n255\n" + std::string(20000, '\xfe'));
  expect_error(yaml, "image", "20000 x 1 cells");
  // A header that declares more pixels than the file holds fails before they are allocated.
  write("small.pgm", "P5\n2000000000 2000000000\n255\n\xfe");
  expect_error(yaml, "image", "2000000000 x 2000000000 pixels");
}

TEST_F(MapIoTest, MissingOrBrokenFilesAreNamed) {
  try {
    load_map_server_yaml(dir_ / "absent.yaml");
    FAIL();
  } catch (const MapIoError& e) {
    EXPECT_EQ(e.file(), dir_ / "absent.yaml");
  }
  const fs::path yaml = write_yaml(kValidYaml);  // small.pgm is not written.
  try {
    load_map_server_yaml(yaml);
    FAIL();
  } catch (const MapIoError& e) {
    EXPECT_EQ(e.file(), dir_ / "small.pgm");
    EXPECT_EQ(e.field(), "image");
    EXPECT_NE(std::string(e.what()).find("small.pgm"), std::string::npos) << e.what();
  }
  write("small.pgm", "P5\n3 2\n255\nab");  // Raster too short.
  expect_error(yaml, "image", "expected 6");
  write("small.pgm", "P6\n3 2\n255\n");
  expect_error(yaml, "image", "P6");
}

// Found by tests/fuzz/map_server_fuzzer (corpus/map_server/crash_image_is_a_folder.txt): an image
// name that resolves to a folder ("image: ." or a NUL byte) threw std::ios_failure, not MapIoError.
TEST_F(MapIoTest, AnImageThatIsNotAFileIsNamed) {
  fs::create_directories(dir_ / "folder.pgm");
  std::string yaml = kValidYaml;
  yaml.replace(yaml.find("small.pgm"), 9, "folder.pgm");
  expect_error(write_yaml(yaml), "image", "not a regular file");
  // The path holds the NUL, so what() ends there; the field still names the image.
  yaml.replace(yaml.find("folder.pgm"), 10, std::string("\0small.pgm", 10));
  expect_error(write_yaml(yaml), "image", dir_.string());
}

// A header may not claim more pixels than its file holds bytes: no allocation from the header.
TEST_F(MapIoTest, APgmHeaderLargerThanItsFileIsRefused) {
  const fs::path yaml = write_yaml(kValidYaml);
  write("small.pgm", "P5\n60000 60000\n255\n\x01\x02");
  expect_error(yaml, "image", "60000 x 60000 pixels");
  write("small.pgm", "P2\n60000 60000\n255\n1 2");
  expect_error(yaml, "image", "60000 x 60000 pixels");
}

}  // namespace
}  // namespace vlpg
