// Black-box tests of the vlpg-nav executable: the README's main-job command path.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "tests/cli/cli_run.h"

namespace {

using vlpg::testing::CliRun;
using vlpg::testing::run_cli;

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("vlpg_cli_test_" + std::to_string(std::random_device{}()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string world() const { return std::string(VLPG_SHARED_DIR) + "/worlds/aws_small_house"; }
  std::string db() const { return (dir_ / "graph.db").string(); }

  std::filesystem::path dir_;
};

TEST_F(CliTest, BuildsPersistsAndAnswersQueriesFromTheFile) {
  const CliRun build = run_cli("survey --world " + world() + " --db " + db(), true);
  ASSERT_EQ(build.exit_code, 0) << build.out;
  EXPECT_NE(build.out.find("100%"), std::string::npos) << "progress is shown";

  // A second process answers from the SQLite file alone (no rebuild: no survey output).
  const CliRun query = run_cli("query --world " + world() + " --db " + db() +
                               " --object bed --object fridge --json");
  ASSERT_EQ(query.exit_code, 0) << query.out;
  const nlohmann::json results = nlohmann::json::parse(query.out);
  ASSERT_EQ(results.size(), 2u);
  // The only bed of the house is at (-6.17, 2.03); its best viewpoint is in the bedroom.
  const nlohmann::json& bed = results[0];
  EXPECT_EQ(bed["object"], "bed");
  ASSERT_FALSE(bed["clusters"].empty());
  const nlohmann::json& best = bed["clusters"][0]["best_node"];
  const double dx = best["pose"]["x"].get<double>() + 6.17;
  const double dy = best["pose"]["y"].get<double>() - 2.03;
  EXPECT_LT(std::hypot(dx, dy), 4.0) << best.dump();
  EXPECT_GT(best["probability"].get<double>(), 0.5);
  // "fridge" is an alias of the refrigerator at (8.70, -1.03).
  const nlohmann::json& fridge = results[1]["clusters"][0]["best_viewpoint"];
  EXPECT_LT(std::hypot(fridge["x"].get<double>() - 8.70, fridge["y"].get<double>() + 1.03), 4.0);
}

TEST_F(CliTest, DemoBuildsOnFirstRunAndReusesTheGraphAfterwards) {
  const CliRun first = run_cli("demo --world " + world() + " --start 0,0,0 --db " + db(), true);
  ASSERT_EQ(first.exit_code, 0) << first.out;
  EXPECT_NE(first.out.find("explore: done"), std::string::npos) << first.out;
  EXPECT_NE(first.out.find("0 collisions"), std::string::npos) << first.out;
  EXPECT_TRUE(std::filesystem::exists(db() + ".explore.png"));
  const CliRun second = run_cli("demo --world " + world() + " --db " + db(), true);
  ASSERT_EQ(second.exit_code, 0) << second.out;
  EXPECT_EQ(second.out.find("explore:"), std::string::npos) << "the second run explored again";
  EXPECT_NE(second.out.find("\"stove\""), std::string::npos);
}

TEST_F(CliTest, QueryRefusesAMissingFileAndFailsOnAWordNotInTheGraph) {
  const std::string house = std::string(VLPG_SOURCE_DIR) + "/server/worlds/two_bedroom_house";
  const CliRun missing =
      run_cli("query --world " + house + " --db " + db() + " --object stove", true);
  EXPECT_EQ(missing.exit_code, 1) << missing.out;
  EXPECT_NE(missing.out.find("no such graph file"), std::string::npos) << missing.out;
  EXPECT_FALSE(std::filesystem::exists(db())) << "a query created the file";

  const CliRun explored = run_cli("explore --world " + house + " --db " + db(), true);
  ASSERT_EQ(explored.exit_code, 0) << explored.out;
  const CliRun cooktop =
      run_cli("query --world " + house + " --db " + db() + " --object cooktop --json", true);
  ASSERT_EQ(cooktop.exit_code, 0) << cooktop.out;
  // A read-only query opens no writer and says "opened" once.
  const std::size_t opened = cooktop.out.find("vlpg db: opened");
  ASSERT_NE(opened, std::string::npos) << cooktop.out;
  EXPECT_NE(cooktop.out.find("read-only", opened), std::string::npos) << cooktop.out;
  EXPECT_EQ(cooktop.out.find("vlpg db: opened", opened + 1), std::string::npos) << cooktop.out;
  const nlohmann::json found = nlohmann::json::parse(
      run_cli("query --world " + house + " --db " + db() + " --object cooktop --json").out);
  ASSERT_FALSE(found[0]["clusters"].empty());
  EXPECT_TRUE(found[0]["found"].get<bool>());
  EXPECT_GT(found[0]["clusters"][0]["best_node"]["probability"].get<double>(), 0.9);

  // A word the simulated encoder does not know: said plainly, exit code 1.
  const CliRun flurbo = run_cli("query --world " + house + " --db " + db() + " --object flurbo");
  EXPECT_EQ(flurbo.exit_code, 1) << flurbo.out;
  EXPECT_EQ(flurbo.out.rfind("\"flurbo\" not found in the graph", 0), 0u) << flurbo.out;
  const nlohmann::json none = nlohmann::json::parse(
      run_cli("query --world " + house + " --db " + db() + " --object flurbo --json").out);
  EXPECT_FALSE(none[0]["found"].get<bool>());
  EXPECT_TRUE(none[0]["clusters"].empty());
  EXPECT_EQ(none[0]["message"], "\"flurbo\" not found in the graph");
}

TEST_F(CliTest, RunsFromAnyFolderWithTheShippedWorld) {
  // No --world: the default world is found beside the executable, not in the working folder.
  const CliRun r = run_cli("survey --db here.sqlite --spacing 1.5", true, dir_.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir_ / "here.sqlite"));
  const CliRun q = run_cli("query --db here.sqlite --object stove", true, dir_.string());
  EXPECT_EQ(q.exit_code, 0) << q.out;
  EXPECT_NE(q.out.find("\"stove\": "), std::string::npos) << q.out;
  // One default file for every command: serve's.
  const CliRun d = run_cli("query --object stove", true, dir_.string());
  EXPECT_NE(d.out.find("vlpg.sqlite: no such graph file"), std::string::npos) << d.out;
}

TEST_F(CliTest, WorldGenerateReproducesTheShippedHouse) {
  const std::string house = std::string(VLPG_SOURCE_DIR) + "/server/worlds/two_bedroom_house";
  const std::string out = (dir_ / "house").string();
  const CliRun r = run_cli("world generate --spec " + house + "/house.json --out " + out, true);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  for (const char* file : {"objects.json", "map.yaml", "map.pgm"}) {
    std::ifstream a(house + "/" + file, std::ios::binary);
    std::ifstream b(out + "/" + file, std::ios::binary);
    const std::string sa((std::istreambuf_iterator<char>(a)), std::istreambuf_iterator<char>());
    const std::string sb((std::istreambuf_iterator<char>(b)), std::istreambuf_iterator<char>());
    EXPECT_FALSE(sa.empty()) << file;
    EXPECT_EQ(sa, sb) << file << " differs from the committed one";
  }
  EXPECT_EQ(run_cli("world generate --spec " + house + "/house.json", true).exit_code, 2);
}

TEST_F(CliTest, WorldSuiteWritesEachSpecItsWorldAndTheManifest) {
  const std::string out = (dir_ / "suite").string();
  const CliRun r = run_cli("world suite --seeds 998-1001 --out " + out, true);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("gen_0999 (training)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("gen_1000 (held-out)"), std::string::npos) << r.out;
  for (const char* world : {"gen_0998", "gen_0999", "gen_1000", "gen_1001"}) {
    for (const char* file : {"house.json", "objects.json", "map.yaml", "map.pgm"}) {
      EXPECT_TRUE(std::filesystem::exists(dir_ / "suite" / world / file)) << world << "/" << file;
    }
  }
  // Each world is what `world generate` makes of its spec.
  const std::string again = (dir_ / "again").string();
  ASSERT_EQ(run_cli("world generate --spec " + out + "/gen_1001/house.json --out " + again, true)
                .exit_code,
            0);
  for (const char* file : {"map.pgm", "map.yaml"}) {
    std::ifstream a(out + "/gen_1001/" + file, std::ios::binary);
    std::ifstream b(again + "/" + file, std::ios::binary);
    const std::string sa((std::istreambuf_iterator<char>(a)), std::istreambuf_iterator<char>());
    const std::string sb((std::istreambuf_iterator<char>(b)), std::istreambuf_iterator<char>());
    EXPECT_EQ(sa, sb) << file;
  }
  const nlohmann::json suite = nlohmann::json::parse(std::ifstream(dir_ / "suite" / "suite.json"));
  ASSERT_EQ(suite["worlds"].size(), 4u);
  EXPECT_EQ(suite["worlds"][1]["split"], "training");
  EXPECT_EQ(suite["worlds"][2]["split"], "held_out");
  EXPECT_EQ(run_cli("world suite --out " + out, true).exit_code, 2);
  EXPECT_EQ(run_cli("world suite --seeds 5-4 --out " + out, true).exit_code, 2);
  EXPECT_EQ(run_cli("world suite --seeds 1-x --out " + out, true).exit_code, 2);
}

TEST_F(CliTest, BadUsageIsExitCodeTwoWithTheFlagNamed) {
  CliRun r = run_cli("query --world " + world() + " --db " + db(), true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("--object"), std::string::npos) << r.out;
  r = run_cli("query --k zero --object bed", true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("--k"), std::string::npos) << r.out;
  r = run_cli("launch", true);
  EXPECT_EQ(r.exit_code, 2);
  r = run_cli("explore --start 1,2", true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("--start"), std::string::npos) << r.out;
  r = run_cli("demo --bogus 1", true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("--bogus"), std::string::npos) << r.out;
  r = run_cli("query --object bed --jsn", true);  // Mistyped as the last flag: no "missing value".
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("unknown flag --jsn"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(db())) << "a refused command wrote nothing";
}

TEST_F(CliTest, AMissingWorldIsAClearFailure) {
  const CliRun r = run_cli("demo --world " + (dir_ / "nowhere").string() + " --db " + db(), true);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("map.yaml"), std::string::npos) << r.out;
}

TEST_F(CliTest, HelpAndBareListEveryCommandUnderCommands) {
  EXPECT_EQ(run_cli("--version").exit_code, 0);
  const CliRun help = run_cli("--help");
  EXPECT_EQ(help.exit_code, 0);
  const CliRun bare = run_cli("", true);
  EXPECT_EQ(bare.exit_code, 2);
  for (const CliRun* r : {&help, &bare}) {
    const std::size_t commands = r->out.find("Commands:");
    const std::size_t flags = r->out.find("Flags");
    ASSERT_NE(commands, std::string::npos) << r->out;
    for (const char* command :
         {"serve", "demo", "explore", "survey", "query", "eval", "sim-robot", "world generate"}) {
      const std::size_t at = r->out.find(std::string("vlpg-nav ") + command, commands);
      EXPECT_LT(at, flags) << command << " is not listed under Commands:\n" << r->out;
    }
  }
}

}  // namespace
