#include <cstdio>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "server/api/error_mapping.h"
#include "server/api/map_json.h"
#include "server/api/serve_context.h"
#include "server/http/api_error.h"
#include "server/http/json_body.h"

namespace vlpg::server {
namespace {

using nlohmann::json;

// map_saver's trinary PGM (the values of core/map/map_io.h): row 0 at the top.
std::string map_pgm(const OccupancyGrid& g) {
  std::string out =
      "P5\n" + std::to_string(g.width()) + " " + std::to_string(g.height()) + "\n255\n";
  out.reserve(out.size() + g.data().size());
  for (int y = g.height() - 1; y >= 0; --y) {
    for (int x = 0; x < g.width(); ++x) {
      const std::int8_t v = g.value({x, y});
      const unsigned char pixel = v < 0 ? 205 : (v <= 19 ? 254 : (v >= 65 ? 0 : 205));
      out.push_back(static_cast<char>(pixel));
    }
  }
  return out;
}

std::string map_yaml(const OccupancyGrid& g) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "image: map.pgm\nmode: trinary\nresolution: %.9g\norigin: [%.9g, %.9g, %.9g]\n"
                "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
                g.resolution(), g.origin().x, g.origin().y, g.origin().theta);
  return buf;
}

http::HttpResponse text(std::string content_type, std::string body) {
  http::HttpResponse r;
  r.content_type = std::move(content_type);
  r.body = std::move(body);
  return r;
}

}  // namespace

void register_map_routes(http::Router& router, ServeContext& context) {
  GraphService& g = context.graph;
  const std::shared_ptr<http::StreamHub> hub = context.hub;
  using http::RouteAccess;
  using http::RouteRequest;
  router.add("GET", "/api/v1/map", RouteAccess::kRead,
             [&g](const RouteRequest&) { return http::json_response(200, map_json(*g.map())); });
  router.add("GET", "/api/v1/map.pgm", RouteAccess::kRead, [&g](const RouteRequest&) {
    return text("image/x-portable-graymap", map_pgm(*g.map()));
  });
  router.add("GET", "/api/v1/map.yaml", RouteAccess::kRead,
             [&g](const RouteRequest&) { return text("application/yaml", map_yaml(*g.map())); });
  router.add("PUT", "/api/v1/map", RouteAccess::kMutating, [&g, hub](const RouteRequest& r) {
    OccupancyGrid grid = parse_map(http::parse_object_body(r.http));
    json summary = {{"width", grid.width()}, {"height", grid.height()}};
    try {
      g.replace_map(std::move(grid));
    } catch (const DbError& e) {
      throw to_api_error(e);
    }
    json published = map_json(*g.map());
    published["name"] = "map";
    hub->publish(http::StreamTopic::kMap, published);
    return http::json_response(200, summary);
  });
}

}  // namespace vlpg::server
