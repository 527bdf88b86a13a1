// The CI-sized evaluation (issue 5): `vlpg-nav eval` explores the default house into a fresh
// graph, runs a few episodes of two methods, shows progress and writes the report, the JSON
// lines and the figures; bad flags are usage errors.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>

#include "tests/cli/cli_run.h"

namespace {

using vlpg::testing::CliRun;

// The eval command from the repository root (its default world is a relative path).
CliRun run_cli(const std::string& args) {
  return vlpg::testing::run_cli(args, true, VLPG_SOURCE_DIR);
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class EvalCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("vlpg_eval_test_" + std::to_string(std::random_device{}()));
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(EvalCommandTest, ACiSizedRunWritesTablesJsonLinesAndFigures) {
  const CliRun r = run_cli("eval --out " + dir_.string() +
                           " --methods vlpg,vlpg_nav --objects television,oven "
                           "--perturbations nominal,occluded --episodes 2 --jobs 2 --figures 3");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("explore:"), std::string::npos) << "the graph is built first";
  EXPECT_NE(r.out.find("eval: 16/16 episodes"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("SAE"), std::string::npos);

  std::ifstream jsonl(dir_ / "episodes.jsonl");
  int lines = 0;
  for (std::string line; std::getline(jsonl, line); ++lines) {
    const nlohmann::json e = nlohmann::json::parse(line);
    EXPECT_TRUE(e["method"] == "vlpg" || e["method"] == "vlpg_nav");
    EXPECT_GE(e["seed"].get<int>(), 1000) << "reports use the held-out seeds";
    EXPECT_GE(e["sae_term"].get<double>(), 0.0);
    EXPECT_LE(e["sae_term"].get<double>(), 1.0);
  }
  EXPECT_EQ(lines, 16);

  const std::string report = read_file(dir_ / "report.md");
  EXPECT_NE(report.find("Table I"), std::string::npos);
  EXPECT_NE(report.find("Table II"), std::string::npos);
  EXPECT_NE(report.find("| Television |"), std::string::npos);
  EXPECT_NE(report.find("VLPG-Nav (paper)"), std::string::npos);
  EXPECT_NE(report.find("vlpg-nav eval --out"), std::string::npos) << "the command is recorded";
  EXPECT_GT(std::filesystem::file_size(dir_ / "figures" / "vlpg_nav.png"), 1000u);
}

TEST_F(EvalCommandTest, RefusesAGraphWithoutAFinishedExploration) {
  // A survey writes nodes but no "explored" map, like an exploration killed half-way.
  const std::string db = (dir_ / "partial.sqlite").string();
  ASSERT_EQ(run_cli("survey --db " + db + " --spacing 1.5").exit_code, 0);
  const CliRun r = run_cli("eval --db " + db + " --out " + (dir_ / "out").string() +
                           " --methods vlpg --objects oven --perturbations nominal --episodes 1");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("no finished exploration"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "out" / "report.md"));
}

// The words bash reads from 'line' after its first, one per line.
std::string words_after_program(const std::string& line) {
  const std::string script = "printf '%s\\n' " + line.substr(line.find(' ') + 1);
  std::string quoted(1, '\'');
  for (const char c : script) {
    if (c == '\'') {
      quoted.append("'\\''");
    } else {
      quoted.push_back(c);
    }
  }
  quoted.push_back('\'');
  FILE* pipe = popen(("bash -c " + quoted).c_str(), "r");
  std::string out;
  std::array<char, 256> buffer{};
  while (pipe != nullptr && fgets(buffer.data(), buffer.size(), pipe) != nullptr) {
    out += buffer.data();
  }
  if (pipe != nullptr) pclose(pipe);
  return out;
}

TEST_F(EvalCommandTest, ASuiteRunAveragesOverWorldsAndRecordsAPasteableCommand) {
  const std::string suite = (dir_ / "suite").string();
  ASSERT_EQ(run_cli("world suite --seeds 1000-1000 --out " + suite).exit_code, 0);
  const std::filesystem::path out = dir_ / "suite report";  // A space to quote.
  const CliRun r = run_cli("eval --suite " + suite + " --out '" + out.string() +
                           "' --methods vlpg --perturbations nominal --episodes 1 --jobs 2 "
                           "--figures 0");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("eval --suite: gen_1000 (8 objects)"), std::string::npos) << r.out;
  const std::string md = read_file(out / "suite.md");
  EXPECT_NE(md.find("| VLPG (Baseline 2) | 1 | 8 |"), std::string::npos) << md;
  EXPECT_NE(md.find("## SAE per object size"), std::string::npos);
  EXPECT_NE(md.find("## SAE per object height"), std::string::npos);
  EXPECT_NE(md.find("| gen_1000 |"), std::string::npos);
  EXPECT_GT(std::filesystem::file_size(out / "suite.png"), 1000u);
  EXPECT_TRUE(std::filesystem::exists(out / "gen_1000" / "report.md"));
  // The recorded command pastes into a shell: bash reads the same words back.
  const std::size_t begin = md.find("```\n") + 4;
  const std::string line = md.substr(begin, md.find('\n', begin) - begin);
  EXPECT_EQ(line.rfind("vlpg-nav eval --suite ", 0), 0u) << line;
  std::string expected_word = out.string();
  expected_word.push_back('\n');
  EXPECT_NE(words_after_program(line).find(expected_word), std::string::npos) << line;
  EXPECT_EQ(run_cli("eval --suite " + suite + " --db x.sqlite").exit_code, 2);
  EXPECT_EQ(run_cli("eval --suite " + suite + " --split tuning").exit_code, 2);
}

TEST_F(EvalCommandTest, BadFlagsAreUsageErrors) {
  EXPECT_EQ(run_cli("eval --methods teleport").exit_code, 2);
  EXPECT_EQ(run_cli("eval --perturbations earthquake").exit_code, 2);
  EXPECT_EQ(run_cli("eval --episodes 0").exit_code, 2);
  EXPECT_EQ(run_cli("eval --frobnicate 1").exit_code, 2);
  const CliRun help = run_cli("eval --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--perturbations"), std::string::npos);
}

}  // namespace
