#include "server/http/log_line_buffer.h"

#include <utility>

namespace vlpg::server::http {

LogLineBuffer::LogLineBuffer(JsonLog& log, std::string msg, std::chrono::milliseconds update_period)
    : log_(log), msg_(std::move(msg)), update_period_(update_period) {}

LogLineBuffer::~LogLineBuffer() {
  const std::lock_guard lock(mutex_);
  end_line(false);  // A last line without its end still reaches the log.
}

LogLineBuffer::int_type LogLineBuffer::overflow(int_type c) {
  if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
  const std::lock_guard lock(mutex_);
  put(traits_type::to_char_type(c));
  return c;
}

std::streamsize LogLineBuffer::xsputn(const char* s, std::streamsize n) {
  const std::lock_guard lock(mutex_);
  for (std::streamsize i = 0; i < n; ++i) put(s[i]);
  return n;
}

void LogLineBuffer::put(char c) {
  if (c == '\n' || c == '\r') {
    end_line(c == '\r');
  } else {
    line_ += c;
  }
}

void LogLineBuffer::end_line(bool update) {
  const auto last = line_.find_last_not_of(' ');
  if (last == std::string::npos) {
    line_.clear();
    return;
  }
  line_.resize(last + 1);
  const auto now = std::chrono::steady_clock::now();
  if (!update || now - last_update_ >= update_period_) {
    if (update) last_update_ = now;
    log_.info(msg_, {{"text", line_}});
  }
  line_.clear();
}

}  // namespace vlpg::server::http
