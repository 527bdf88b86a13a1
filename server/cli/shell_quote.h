#ifndef VLPG_SERVER_CLI_SHELL_QUOTE_H_
#define VLPG_SERVER_CLI_SHELL_QUOTE_H_

#include <span>
#include <string>

namespace vlpg::server {

// 'word' as a POSIX shell reads it back as one word: unchanged when it holds only letters,
// digits and -_./,:=+@%, else in single quotes (a ' inside as '\'').
std::string shell_quote(const std::string& word);

// 'program' and 'args', each shell_quote()d, joined by spaces: a line to paste into a shell.
std::string shell_command_line(const std::string& program, std::span<const std::string> args);

}  // namespace vlpg::server

#endif  // VLPG_SERVER_CLI_SHELL_QUOTE_H_
