#include "server/cli/eval_file_error.h"

#include <utility>

namespace vlpg::server {

EvalFileError::EvalFileError(std::filesystem::path file, int line, std::string field,
                             const std::string& message)
    : std::runtime_error((file.empty() ? std::string() : file.string() + ":") +
                         (line > 0 ? std::to_string(line) + ": " : std::string()) + field + " " +
                         message),
      file_(std::move(file)),
      line_(line),
      field_(std::move(field)),
      message_(message) {}

}  // namespace vlpg::server
