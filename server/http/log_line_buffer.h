#ifndef VLPG_SERVER_HTTP_LOG_LINE_BUFFER_H_
#define VLPG_SERVER_HTTP_LOG_LINE_BUFFER_H_

#include <chrono>
#include <mutex>
#include <streambuf>
#include <string>

#include "server/http/json_log.h"

namespace vlpg::server::http {

// A stream buffer that turns free-form text (the explorer's progress, a library's std::clog
// line) into structured log lines {"msg": msg, "text": line}, so that the log stays one JSON
// object per line on a terminal and in a file alike. A line ends at '\n' or '\r'; lines ended
// by '\r' (a terminal's in-place updates) are kept at most once per 'update_period'.
class LogLineBuffer : public std::streambuf {
 public:
  LogLineBuffer(JsonLog& log, std::string msg,
                std::chrono::milliseconds update_period = std::chrono::seconds(1));
  ~LogLineBuffer() override;

 protected:
  int_type overflow(int_type c) override;
  std::streamsize xsputn(const char* s, std::streamsize n) override;

 private:
  void put(char c);  // Under mutex_.
  void end_line(bool update);

  JsonLog& log_;
  std::string msg_;
  std::chrono::milliseconds update_period_;
  std::chrono::steady_clock::time_point last_update_{};
  std::mutex mutex_;
  std::string line_;
};

}  // namespace vlpg::server::http

#endif  // VLPG_SERVER_HTTP_LOG_LINE_BUFFER_H_
