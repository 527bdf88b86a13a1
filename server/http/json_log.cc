#include "server/http/json_log.h"

#include <chrono>
#include <cstdio>
#include <ctime>

namespace vlpg::server::http {
namespace {

std::string utc_now() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()) %
                  std::chrono::seconds(1);
  std::tm tm{};
  gmtime_r(&seconds, &tm);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", tm.tm_year + 1900,
                tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec,
                static_cast<int>(ms.count()));
  return buf;
}

}  // namespace

void JsonLog::info(std::string_view msg, const nlohmann::json& fields) {
  write("info", msg, fields);
}
void JsonLog::warn(std::string_view msg, const nlohmann::json& fields) {
  write("warn", msg, fields);
}
void JsonLog::error(std::string_view msg, const nlohmann::json& fields) {
  write("error", msg, fields);
}

void JsonLog::write(std::string_view level, std::string_view msg, const nlohmann::json& fields) {
  nlohmann::json line = {{"ts", utc_now()}, {"level", level}, {"msg", msg}};
  if (fields.is_object()) {
    for (const auto& [k, v] : fields.items()) line[k] = v;
  }
  // Replace invalid UTF-8 (e.g. a client's path) rather than throw from a log call.
  const std::string text = line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  const std::lock_guard lock(mutex_);
  out_ << text << '\n' << std::flush;
}

}  // namespace vlpg::server::http
