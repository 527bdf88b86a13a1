// The router's path and query parsing (server/http/router, http_types, static_files), with
// handlers that read their parameters as the service's routes do.
// Input: "<method> <target>\n<Authorization header>".
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "server/http/api_error.h"
#include "server/http/json_body.h"
#include "server/http/router.h"
#include "server/http/static_files.h"
#include "tests/fuzz/fuzz_util.h"

namespace {

namespace http = vlpg::server::http;
using nlohmann::json;

constexpr char kToken[] = "fuzz-token";
constexpr char kSecret[] = "a file outside the web root";

// As server/api/mission_routes: an id parameter whose error names the raw value.
std::int64_t mission_id(const http::RouteRequest& r) {
  try {
    return http::id_param(r, "id");
  } catch (const http::ApiError&) {
    throw http::ApiError(404, "not_found", "no mission " + r.params.at("id"), "id");
  }
}

http::HttpResponse list(const http::RouteRequest& r) {
  if (const std::string* s = r.query("state"); s && *s != "accepted") {
    throw http::ApiError(400, "invalid_value", "unknown state '" + *s + "'", "state");
  }
  return http::json_response(200, {{"limit", http::query_integer(r, "limit", 50, 1, 1000)},
                                   {"before", http::query_integer(r, "before", 0, 0, INT64_MAX)}});
}

struct Site {
  vlpg::fuzz::ScratchDir scratch;
  http::StaticFiles files;
  http::Router router{kToken};

  Site() : files(make_root(scratch)) {
    using http::RouteAccess;
    const auto node = [](const http::RouteRequest& r) {
      return http::json_response(200, {{"id", http::id_param(r, "id")}});
    };
    const auto mission = [](const http::RouteRequest& r) {
      return http::json_response(200, {{"id", mission_id(r)}});
    };
    router.add("GET", "/healthz", RouteAccess::kRead, [](const http::RouteRequest&) {
      return http::json_response(200, {{"ok", true}});
    });
    router.add("GET", "/api/v1/graph/nodes", RouteAccess::kRead, list);
    router.add("GET", "/api/v1/graph/nodes/{id}", RouteAccess::kRead, node);
    router.add("DELETE", "/api/v1/graph/nodes/{id}", RouteAccess::kMutating, node);
    router.add("POST", "/api/v1/graph/nodes/{id}/retire", RouteAccess::kMutating, node);
    router.add("GET", "/api/v1/missions", RouteAccess::kRead, list);
    router.add("GET", "/api/v1/missions/{id}", RouteAccess::kRead, mission);
    router.add("POST", "/api/v1/missions/{id}/cancel", RouteAccess::kMutating, mission);
    router.add("GET", "/api/v1/missions/{id}/events", RouteAccess::kRead, mission);
    router.set_fallback([this](const http::RouteRequest& r) { return files.serve(r.http.path); });
  }

  // web/index.html under the scratch folder, a secret beside web/ and a link to it inside.
  static std::filesystem::path make_root(const vlpg::fuzz::ScratchDir& scratch) {
    std::filesystem::create_directories(scratch.path() / "web" / "js");
    scratch.write("web/index.html", "<html></html>");
    scratch.write("web/js/app.js", "export {};");
    scratch.write("secret.txt", kSecret);
    std::filesystem::create_symlink(scratch.path() / "secret.txt",
                                    scratch.path() / "web" / "escape.txt");
    return scratch.path() / "web";
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Site site;
  const std::string_view input = vlpg::fuzz::as_text(data, size);
  const std::string_view line = input.substr(0, input.find('\n'));
  const std::size_t space = line.find(' ');
  if (space == std::string_view::npos) return 0;
  http::HttpRequest request;
  request.method = std::string(line.substr(0, space));
  request.target = std::string(line.substr(space + 1));
  if (line.size() < input.size())
    request.authorization = std::string(input.substr(line.size() + 1));
  http::split_target(request.target, request.path, request.query);
  vlpg::fuzz::check(request.path == request.target.substr(0, request.target.find('?')),
                    "the path is the target before '?'");

  const http::Dispatched dispatched = site.router.dispatch(request);
  const http::HttpResponse& response = dispatched.response;
  vlpg::fuzz::check(vlpg::fuzz::well_formed(response), "every request gets a well-formed answer");
  if (dispatched.route == "static" && response.status == 200) {
    vlpg::fuzz::check(response.body.find(kSecret) == std::string::npos,
                      "no file outside the web root is served");
  }
  if (dispatched.route != "static" && dispatched.route != "unmatched" &&
      request.authorization != std::string("Bearer ") + kToken && request.method != "GET") {
    vlpg::fuzz::check(response.status == 401, "a mutating route without the token answers 401");
  }
  return 0;
}
