#ifndef VLPG_SERVER_HTTP_HTTP_TYPES_H_
#define VLPG_SERVER_HTTP_HTTP_TYPES_H_

#include <map>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <utility>
#include <vector>

namespace vlpg::server::http {

// One HTTP request as the router and the handlers see it, free of Beast types so that the
// handlers' translation units do not compile Beast.
struct HttpRequest {
  std::string method;  // "GET", "POST", ... as sent.
  std::string target;  // The raw request target, e.g. "/api/v1/graph/nodes?offset=10".
  std::string path;    // The target before '?', still percent-encoded.
  std::map<std::string, std::string> query;  // Decoded query parameters (last one wins).
  std::string authorization;                 // The Authorization header, empty when absent.
  std::string content_type;                  // The Content-Type header, empty when absent.
  std::string body;
};

// What a handler answers. 'headers' are added to the standard ones (Server, Content-Type,
// Content-Length, Connection).
struct HttpResponse {
  unsigned status = 200;
  std::string content_type = "application/json";
  std::string body;
  std::vector<std::pair<std::string, std::string>> headers;
};

// A request routed to a handler, with the values of the pattern's '{name}' segments.
struct RouteRequest {
  const HttpRequest& http;
  std::map<std::string, std::string> params;

  // The query parameter 'name', or nullptr when absent.
  const std::string* query(const std::string& name) const;
};

// 'body' serialized as the JSON response body with 'status'; invalid UTF-8 in its strings is
// replaced by U+FFFD.
HttpResponse json_response(unsigned status, const nlohmann::json& body);

// Splits 'target' into the path and its decoded query parameters.
void split_target(const std::string& target, std::string& path,
                  std::map<std::string, std::string>& query);

// Percent-decodes 'text' ('+' stays '+'); returns false on a malformed escape.
bool percent_decode(const std::string& text, std::string& out);

}  // namespace vlpg::server::http

#endif  // VLPG_SERVER_HTTP_HTTP_TYPES_H_
