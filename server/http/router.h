#ifndef VLPG_SERVER_HTTP_ROUTER_H_
#define VLPG_SERVER_HTTP_ROUTER_H_

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "server/http/http_types.h"

namespace vlpg::server::http {

// Whether a route changes state: mutating routes need the bearer token when one is set.
enum class RouteAccess { kRead, kMutating };

using Handler = std::function<HttpResponse(const RouteRequest&)>;

// The response of one dispatch and the route that produced it (for metrics labels).
struct Dispatched {
  HttpResponse response;
  std::string route;  // The matching pattern, "static", or "unmatched".
};

// Maps (method, path pattern) to handlers. Patterns are '/'-separated literal segments and
// '{name}' segments matching one non-empty segment, e.g. "/api/v1/graph/nodes/{id}".
// Register every route before the server starts; dispatch() is then safe from any thread.
class Router {
 public:
  // 'bearer_token' empty: no authentication. Otherwise kMutating routes answer 401 unless the
  // request carries "Authorization: Bearer <bearer_token>".
  explicit Router(std::string bearer_token);

  // Throws std::invalid_argument for an empty method, a pattern not starting with '/', or a
  // (method, pattern) pair registered twice.
  void add(std::string method, std::string pattern, RouteAccess access, Handler handler);
  // Serves GET requests outside "/api/" that no route matched (the static files).
  void set_fallback(Handler handler);
  // Called with the message of an unexpected exception a handler threw (it becomes a 500, or
  // a 400 malformed_json for a JSON library error; the library's text never reaches a client).
  void set_internal_error_sink(std::function<void(std::string_view)> sink);

  // Routes 'request' and runs its handler. Never throws: ApiError becomes its JSON error,
  // a JSON library error a 400, anything else a 500 (both reported to the sink). Unknown paths give
  // 404, known paths with another method 405 with an Allow header.
  Dispatched dispatch(const HttpRequest& request) const;

  // True when no token is set or 'request' carries "Authorization: Bearer <token>".
  bool authorized(const HttpRequest& request) const;

 private:
  struct Route {
    std::string method;
    std::string pattern;
    std::vector<std::string> segments;
    RouteAccess access;
    Handler handler;
  };

  HttpResponse run(const Handler& handler, const RouteRequest& request) const;

  std::string token_;
  std::vector<Route> routes_;
  Handler fallback_;
  std::function<void(std::string_view)> internal_error_sink_;
};

}  // namespace vlpg::server::http

#endif  // VLPG_SERVER_HTTP_ROUTER_H_
