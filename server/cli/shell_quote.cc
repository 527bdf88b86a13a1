#include "server/cli/shell_quote.h"

#include <algorithm>
#include <cctype>
#include <string_view>

namespace vlpg::server {
namespace {

bool is_plain(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 ||
         std::string_view("-_./,:=+@%").find(c) != std::string_view::npos;
}

}  // namespace

std::string shell_quote(const std::string& word) {
  if (!word.empty() && std::all_of(word.begin(), word.end(), is_plain)) return word;
  std::string quoted(1, '\'');
  for (const char c : word) {
    if (c == '\'') {
      quoted.append("'\\''");  // Close, an escaped quote, reopen.
    } else {
      quoted.push_back(c);
    }
  }
  quoted.push_back('\'');
  return quoted;
}

std::string shell_command_line(const std::string& program, std::span<const std::string> args) {
  std::string line = program;
  for (const std::string& a : args) {
    line.push_back(' ');
    line.append(shell_quote(a));
  }
  return line;
}

}  // namespace vlpg::server
