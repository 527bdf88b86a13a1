#ifndef VLPG_TESTS_CLI_CLI_RUN_H_
#define VLPG_TESTS_CLI_CLI_RUN_H_

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace vlpg::testing {

struct CliRun {
  int exit_code = -1;
  std::string out;
};

// Runs the vlpg-nav executable with 'args' through the shell, from 'cwd' when not empty; stdout
// captured, stderr appended after it when 'merge_stderr'.
inline CliRun run_cli(const std::string& args, bool merge_stderr = false,
                      const std::string& cwd = "") {
  const std::string command = (cwd.empty() ? "" : "cd " + cwd + " && ") + VLPG_CLI_PATH + " " +
                              args + (merge_stderr ? " 2>&1" : " 2>/dev/null");
  CliRun run;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) run.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

}  // namespace vlpg::testing

#endif  // VLPG_TESTS_CLI_CLI_RUN_H_
