#include "server/http/http_types.h"

#include <nlohmann/json.hpp>

namespace vlpg::server::http {
namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

const std::string* RouteRequest::query(const std::string& name) const {
  const auto it = http.query.find(name);
  return it == http.query.end() ? nullptr : &it->second;
}

HttpResponse json_response(unsigned status, const nlohmann::json& body) {
  HttpResponse r;
  r.status = status;
  // Strings echoed from a request (a path, a query value) may be invalid UTF-8: replace those
  // bytes with U+FFFD rather than throw, so that every request gets its answer.
  r.body = body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  return r;
}

bool percent_decode(const std::string& text, std::string& out) {
  out.clear();
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '%') {
      out.push_back(text[i]);
      continue;
    }
    if (i + 2 >= text.size()) return false;
    const int hi = hex_value(text[i + 1]);
    const int lo = hex_value(text[i + 2]);
    if (hi < 0 || lo < 0) return false;
    out.push_back(static_cast<char>(hi * 16 + lo));
    i += 2;
  }
  return true;
}

void split_target(const std::string& target, std::string& path,
                  std::map<std::string, std::string>& query) {
  const std::size_t q = target.find('?');
  path = target.substr(0, q);
  query.clear();
  if (q == std::string::npos) return;
  std::size_t start = q + 1;
  while (start <= target.size()) {
    std::size_t end = target.find('&', start);
    if (end == std::string::npos) end = target.size();
    const std::string pair = target.substr(start, end - start);
    if (!pair.empty()) {
      const std::size_t eq = pair.find('=');
      std::string key;
      std::string value;
      // A malformed escape keeps the raw text; the handler's value check then rejects it.
      if (!percent_decode(pair.substr(0, eq), key)) key = pair.substr(0, eq);
      const std::string raw = eq == std::string::npos ? "" : pair.substr(eq + 1);
      if (!percent_decode(raw, value)) value = raw;
      query[key] = value;
    }
    start = end + 1;
  }
}

}  // namespace vlpg::server::http
