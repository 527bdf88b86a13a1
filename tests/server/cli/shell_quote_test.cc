#include "server/cli/shell_quote.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <string>
#include <vector>

namespace vlpg::server {
namespace {

// What bash makes of 'line' as a command line: its words after the program, one per line.
std::string words_bash_reads(const std::string& line) {
  // The program word is replaced by printf, which prints each argument on its own line.
  const std::string args = line.substr(line.find(' ') + 1);
  const std::string command = "bash -c " + shell_quote("printf '%s\\n' " + args);
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  EXPECT_NE(pipe, nullptr);
  if (pipe == nullptr) return out;
  std::array<char, 256> buffer;
  while (fgets(buffer.data(), buffer.size(), pipe) != nullptr) out += buffer.data();
  EXPECT_EQ(pclose(pipe), 0);
  return out;
}

TEST(ShellQuoteTest, PlainWordsStayAsTheyAre) {
  EXPECT_EQ(shell_quote("--objects"), "--objects");
  EXPECT_EQ(shell_quote("television,oven"), "television,oven");
  EXPECT_EQ(shell_quote("out/dir-1_2.x"), "out/dir-1_2.x");
}

TEST(ShellQuoteTest, OtherWordsAreSingleQuoted) {
  EXPECT_EQ(shell_quote("bar stool,oven"), "'bar stool,oven'");
  EXPECT_EQ(shell_quote(""), "''");
  EXPECT_EQ(shell_quote("it's"), "'it'\\''s'");
}

TEST(ShellQuoteTest, BashReadsTheLineBackAsTheSameWords) {
  const std::vector<std::string> args = {"--objects",
                                         "bar stool,coffee table",
                                         "--out",
                                         "my dir/$HOME",
                                         "it's \"quoted\"",
                                         "a;b|c&d",
                                         "*",
                                         ""};
  const std::string line = shell_command_line("vlpg-nav eval", args);
  std::string expected = "eval\n";  // "vlpg-nav eval": the first word after the program.
  for (const std::string& a : args) expected += a + "\n";
  EXPECT_EQ(words_bash_reads(line), expected) << line;
}

}  // namespace
}  // namespace vlpg::server
