#include "server/service/install_paths.h"

#include <gtest/gtest.h>

#include <fstream>
#include <random>

namespace vlpg::server {
namespace {

class InstallPathsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = std::filesystem::temp_directory_path() /
            ("vlpg_install_paths_" + std::to_string(std::random_device{}()));
    std::filesystem::create_directories(root_);
  }
  void TearDown() override { std::filesystem::remove_all(root_); }
  void touch(const std::filesystem::path& p) const {
    std::filesystem::create_directories((root_ / p).parent_path());
    std::ofstream(root_ / p) << "x";
  }
  std::filesystem::path root_;
};

TEST_F(InstallPathsTest, AnInstallPrefixWinsOverTheSystemShare) {
  touch("prefix/bin/vlpg-nav");
  touch("prefix/share/vlpg-nav/web/index.html");
  touch("usr/share/vlpg-nav/web/index.html");
  const InstallPaths paths{root_ / "prefix/bin/vlpg-nav", root_ / "usr/share/vlpg-nav"};
  EXPECT_EQ(paths.resolve("web", "web"), root_ / "prefix/share/vlpg-nav/web");
}

TEST_F(InstallPathsTest, ABuildTreeFindsItsSourceTree) {
  touch("repo/CMakeLists.txt");
  touch("repo/server/worlds/house/map.yaml");
  touch("repo/build/server/vlpg-nav");
  const InstallPaths paths{root_ / "repo/build/server/vlpg-nav", root_ / "none"};
  EXPECT_EQ(paths.resolve("worlds/house", "server/worlds/house"),
            root_ / "repo/server/worlds/house");
}

TEST_F(InstallPathsTest, TheImageUsesTheSystemShareElseThePathAsGiven) {
  touch("usr/local/bin/vlpg-nav");
  touch("usr/share/vlpg-nav/worlds/house/map.yaml");
  const InstallPaths image{root_ / "usr/local/bin/vlpg-nav", root_ / "usr/share/vlpg-nav"};
  EXPECT_EQ(image.resolve("worlds/house", "server/worlds/house"),
            root_ / "usr/share/vlpg-nav/worlds/house");
  const InstallPaths bare{root_ / "usr/local/bin/vlpg-nav", root_ / "empty"};
  EXPECT_EQ(bare.resolve("worlds/house", "server/worlds/house"), "server/worlds/house");
}

TEST_F(InstallPathsTest, ThisBuildFindsTheShippedWorldAndDashboard) {
  EXPECT_TRUE(std::filesystem::exists(default_world_dir() / "map.yaml")) << default_world_dir();
  EXPECT_TRUE(std::filesystem::exists(default_web_root() / "index.html")) << default_web_root();
}

}  // namespace
}  // namespace vlpg::server
