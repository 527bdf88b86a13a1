#ifndef VLPG_SERVER_HTTP_ORIGIN_POLICY_H_
#define VLPG_SERVER_HTTP_ORIGIN_POLICY_H_

#include <string>
#include <string_view>
#include <vector>

namespace vlpg::server::http {

// Which Host and Origin headers the service answers. The service runs on the user's machine,
// often without a token, so any web page the user opens could otherwise reach it: a
// cross-site form or fetch (a "simple" request needs no CORS preflight), a WebSocket (browsers
// apply no CORS to those) or DNS rebinding (a hostile name re-pointed at 127.0.0.1, so the
// page is "same-origin" with the service). Browsers always send Host, and Origin on the
// requests that matter; robots, tools and curl may send neither and are not affected.
class OriginPolicy {
 public:
  // 'bind': the listening address. 'allowed_hosts': further host names the service is reached
  // by (e.g. "robot.local"), compared case-insensitively. 'allowed_origins': further origins
  // (e.g. "https://app.foxglove.dev") that may send mutating requests and open WebSockets.
  OriginPolicy(std::string bind, std::vector<std::string> allowed_hosts,
               std::vector<std::string> allowed_origins);

  // True when the Host header 'host' (port optional; empty: none sent) names this service: an
  // absent Host, "localhost" or a "*.localhost" name, a loopback address, the bound address,
  // 'local_address' (the address the connection arrived at) or an allowed host.
  bool host_allowed(std::string_view host, std::string_view local_address) const;

  // True when the Origin header 'origin' (empty: none sent) is absent, the service's own
  // ("http://" or "https://" followed by the request's 'host') or an allowed origin. "null"
  // (a sandboxed frame, a file:// page) is never allowed.
  bool origin_allowed(std::string_view origin, std::string_view host) const;

 private:
  std::string bind_;
  std::vector<std::string> allowed_hosts_;    // Lower case.
  std::vector<std::string> allowed_origins_;  // Lower case.
};

// The host part of a Host header value ("[::1]:8080" -> "::1", "Example:80" -> "example"),
// lower case and without a trailing dot; empty when 'host' is malformed.
std::string host_name(std::string_view host);

// True when 'origin' is "http://" or "https://" followed by a Host value (no path).
bool valid_origin(std::string_view origin);

}  // namespace vlpg::server::http

#endif  // VLPG_SERVER_HTTP_ORIGIN_POLICY_H_
