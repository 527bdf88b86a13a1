#ifndef VLPG_SERVER_HTTP_JSON_LOG_H_
#define VLPG_SERVER_HTTP_JSON_LOG_H_

#include <mutex>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string_view>

namespace vlpg::server::http {

// Structured logs: one JSON object per line, {"ts": ISO-8601 UTC with ms, "level", "msg",
// ...fields}, written whole under a lock so lines from several threads never interleave.
class JsonLog {
 public:
  // Writes to 'out', which must outlive the log.
  explicit JsonLog(std::ostream& out) : out_(out) {}

  void info(std::string_view msg, const nlohmann::json& fields = nlohmann::json::object());
  void warn(std::string_view msg, const nlohmann::json& fields = nlohmann::json::object());
  void error(std::string_view msg, const nlohmann::json& fields = nlohmann::json::object());

 private:
  void write(std::string_view level, std::string_view msg, const nlohmann::json& fields);

  std::mutex mutex_;
  std::ostream& out_;
};

}  // namespace vlpg::server::http

#endif  // VLPG_SERVER_HTTP_JSON_LOG_H_
