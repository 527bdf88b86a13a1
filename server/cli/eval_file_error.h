#ifndef VLPG_SERVER_CLI_EVAL_FILE_ERROR_H_
#define VLPG_SERVER_CLI_EVAL_FILE_ERROR_H_

#include <filesystem>
#include <stdexcept>
#include <string>

namespace vlpg::server {

// An episode record or JSON-lines file that could not be read or written: names the file, the
// 1-based line (0: none) and the JSON field at fault.
class EvalFileError : public std::runtime_error {
 public:
  EvalFileError(std::filesystem::path file, int line, std::string field,
                const std::string& message);
  const std::filesystem::path& file() const { return file_; }
  int line() const { return line_; }
  const std::string& field() const { return field_; }
  const std::string& message() const { return message_; }

 private:
  std::filesystem::path file_;
  int line_;
  std::string field_;
  std::string message_;
};

}  // namespace vlpg::server

#endif  // VLPG_SERVER_CLI_EVAL_FILE_ERROR_H_
