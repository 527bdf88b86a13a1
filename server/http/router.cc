#include "server/http/router.h"

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <utility>

#include "server/http/api_error.h"

namespace vlpg::server::http {
namespace {

std::vector<std::string> split_path(std::string_view path) {
  std::vector<std::string> segments;
  std::size_t start = 1;
  while (start <= path.size()) {
    std::size_t end = path.find('/', start);
    if (end == std::string_view::npos) end = path.size();
    segments.emplace_back(path.substr(start, end - start));
    start = end + 1;
  }
  return segments;
}

bool is_param(const std::string& segment) {
  return segment.size() > 2 && segment.front() == '{' && segment.back() == '}';
}

// Matches 'path' (split) against 'pattern'; fills 'params' with decoded '{name}' values.
bool match(const std::vector<std::string>& pattern, const std::vector<std::string>& path,
           std::map<std::string, std::string>& params) {
  if (pattern.size() != path.size()) return false;
  params.clear();
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    if (is_param(pattern[i])) {
      std::string value;
      if (path[i].empty() || !percent_decode(path[i], value)) return false;
      params[pattern[i].substr(1, pattern[i].size() - 2)] = value;
    } else if (pattern[i] != path[i]) {
      return false;
    }
  }
  return true;
}

// Compares without an early exit so the time does not reveal how much of the token matched.
bool constant_time_equal(std::string_view a, std::string_view b) {
  unsigned char diff = a.size() == b.size() ? 0 : 1;
  for (std::size_t i = 0; i < a.size(); ++i) {
    diff |= static_cast<unsigned char>(a[i] ^ (i < b.size() ? b[i] : 0));
  }
  return diff == 0;
}

}  // namespace

Router::Router(std::string bearer_token) : token_(std::move(bearer_token)) {}

void Router::add(std::string method, std::string pattern, RouteAccess access, Handler handler) {
  if (method.empty()) throw std::invalid_argument("Router::add: empty method");
  if (pattern.empty() || pattern.front() != '/') {
    throw std::invalid_argument("Router::add: pattern must start with '/', got '" + pattern + "'");
  }
  for (const Route& r : routes_) {
    if (r.method == method && r.pattern == pattern) {
      throw std::invalid_argument("Router::add: " + method + " " + pattern +
                                  " is already registered");
    }
  }
  std::vector<std::string> segments = split_path(pattern);
  routes_.push_back(
      {std::move(method), std::move(pattern), std::move(segments), access, std::move(handler)});
}

void Router::set_fallback(Handler handler) { fallback_ = std::move(handler); }

void Router::set_internal_error_sink(std::function<void(std::string_view)> sink) {
  internal_error_sink_ = std::move(sink);
}

bool Router::authorized(const HttpRequest& request) const {
  if (token_.empty()) return true;
  constexpr std::string_view kScheme = "Bearer ";
  const std::string_view header = request.authorization;
  if (header.size() <= kScheme.size() || header.substr(0, kScheme.size()) != kScheme) return false;
  return constant_time_equal(header.substr(kScheme.size()), token_);
}

HttpResponse Router::run(const Handler& handler, const RouteRequest& request) const {
  try {
    return handler(request);
  } catch (const ApiError& e) {
    return error_response(e);
  } catch (const nlohmann::json::exception& e) {
    // A body of an unexpected shape that a handler's strict reader missed: still the client's
    // request, but the library's text is ours (it names internals), so it goes to the log.
    if (internal_error_sink_) internal_error_sink_(e.what());
    return error_response(400, "malformed_json",
                          "the request body does not have the expected shape");
  } catch (const std::exception& e) {
    if (internal_error_sink_) internal_error_sink_(e.what());
    return error_response(500, "internal", "internal error; see the service log");
  } catch (...) {
    if (internal_error_sink_) internal_error_sink_("unknown exception");
    return error_response(500, "internal", "internal error; see the service log");
  }
}

Dispatched Router::dispatch(const HttpRequest& request) const {
  const std::vector<std::string> path = split_path(request.path);
  std::map<std::string, std::string> params;
  std::string allow;
  for (const Route& r : routes_) {
    if (!match(r.segments, path, params)) continue;
    if (r.method != request.method) {
      allow += (allow.empty() ? "" : ", ") + r.method;
      continue;
    }
    if (r.access == RouteAccess::kMutating && !authorized(request)) {
      HttpResponse denied = error_response(401, "unauthorized",
                                           "this endpoint needs 'Authorization: Bearer <token>'");
      denied.headers.emplace_back("WWW-Authenticate", "Bearer");
      return {std::move(denied), r.pattern};
    }
    return {run(r.handler, RouteRequest{request, params}), r.pattern};
  }
  if (!allow.empty()) {
    HttpResponse r = error_response(405, "method_not_allowed",
                                    request.method + " is not allowed on " + request.path);
    r.headers.emplace_back("Allow", allow);
    return {std::move(r), "unmatched"};
  }
  const bool api = request.path == "/api" || request.path.rfind("/api/", 0) == 0;
  if (!api && fallback_ && request.method == "GET") {
    return {run(fallback_, RouteRequest{request, {}}), "static"};
  }
  if (!api && fallback_) {
    HttpResponse r = error_response(405, "method_not_allowed",
                                    request.method + " is not allowed on static files");
    r.headers.emplace_back("Allow", "GET");
    return {std::move(r), "static"};
  }
  return {error_response(404, "not_found", "no endpoint " + request.path), "unmatched"};
}

}  // namespace vlpg::server::http
