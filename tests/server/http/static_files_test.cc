#include "server/http/static_files.h"

#include <gtest/gtest.h>

#include <fstream>

#include "tests/api/server_process.h"

namespace vlpg::server::http {
namespace {

class StaticFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::filesystem::create_directories(root() / "css");
    std::ofstream(root() / "index.html") << "home";
    std::ofstream(root() / "css" / "site.css") << "body{}";
    std::ofstream(root() / "css" / "index.html") << "css home";
    std::ofstream(dir_.path() / "outside.txt") << "outside";
    std::filesystem::create_symlink(dir_.path() / "outside.txt", root() / "out.txt");
    std::filesystem::create_symlink(root() / "css" / "site.css", root() / "in.css");
  }
  std::filesystem::path root() const { return dir_.path() / "web"; }

  testing::TempDir dir_;
};

TEST_F(StaticFilesTest, ServesFilesAndIndexesWithTheirTypes) {
  const StaticFiles files(root());
  const HttpResponse home = files.serve("/");
  EXPECT_EQ(home.status, 200u);
  EXPECT_EQ(home.body, "home");
  EXPECT_EQ(home.content_type, "text/html; charset=utf-8");
  EXPECT_EQ(files.serve("/css/").body, "css home");
  EXPECT_EQ(files.serve("/css/site.css").content_type, "text/css; charset=utf-8");
  EXPECT_EQ(files.serve("/in.css").body, "body{}");  // A symlink inside the root is fine.
  EXPECT_EQ(files.serve("/css").status, 404u);       // A folder is not a file.
}

TEST_F(StaticFilesTest, NothingOutsideTheRootIsReachable) {
  const StaticFiles files(root());
  for (const char* path :
       {"/../outside.txt", "/css/../../outside.txt", "/%2e%2e/outside.txt",
        "/css/%2E%2e/%2e%2e/outside.txt", "/out.txt", "/missing", "//etc/passwd"}) {
    EXPECT_EQ(files.serve(path).status, 404u) << path;
  }
  EXPECT_EQ(files.serve("/a%00b").status, 400u);
  EXPECT_EQ(files.serve("/a%5cb").status, 400u);
  EXPECT_EQ(files.serve("/%zz").status, 400u);
  EXPECT_EQ(StaticFiles(dir_.path() / "nope").serve("/").status, 404u);
}

}  // namespace
}  // namespace vlpg::server::http
