#include <cstdio>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "server/http/api_error.h"
#include "server/http/base64.h"
#include "server/http/json_body.h"
#include "server/serve_context.h"
#include "server/serve_errors.h"

namespace vlpg::server {
namespace {

using http::ApiError;
using nlohmann::json;

constexpr char kEncoding[] = "base64-int8";
constexpr int kMaxSide = 20000;  // Cells per side a PUT map may have.

json map_json(const OccupancyGrid& g) {
  const std::vector<std::int8_t>& cells = g.data();
  return {{"width", g.width()},
          {"height", g.height()},
          {"resolution", g.resolution()},
          {"origin", {{"x", g.origin().x}, {"y", g.origin().y}, {"theta", g.origin().theta}}},
          {"encoding", kEncoding},
          {"data", http::base64_encode(std::string_view(reinterpret_cast<const char*>(cells.data()),
                                                        cells.size()))}};
}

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

OccupancyGrid parse_map(const json& body) {
  http::expect_object(body, "", {"width", "height", "resolution", "origin", "encoding", "data"});
  const int width =
      static_cast<int>(http::integer(http::required(body, "width", ""), "width", 1, kMaxSide));
  const int height =
      static_cast<int>(http::integer(http::required(body, "height", ""), "height", 1, kMaxSide));
  const double resolution =
      http::finite_number(http::required(body, "resolution", ""), "resolution");
  if (resolution <= 0.0) throw ApiError(422, "invalid_value", "must be > 0", "resolution");
  const Pose2 origin = http::pose_value(http::required(body, "origin", ""), "origin");
  if (const json* e = http::optional(body, "encoding");
      e && http::string_value(*e, "encoding") != kEncoding) {
    throw ApiError(422, "invalid_value", std::string("the only encoding is ") + kEncoding,
                   "encoding");
  }
  const auto bytes =
      http::base64_decode(http::string_value(http::required(body, "data", ""), "data"));
  if (!bytes) throw ApiError(422, "invalid_value", "data is not valid base64", "data");
  const std::size_t cells = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (bytes->size() != cells) {
    throw ApiError(422, "invalid_value",
                   "data holds " + std::to_string(bytes->size()) + " cells, width * height is " +
                       std::to_string(cells),
                   "data");
  }
  std::vector<std::int8_t> values(cells);
  for (std::size_t i = 0; i < cells; ++i) {
    values[i] = static_cast<std::int8_t>(static_cast<unsigned char>((*bytes)[i]));
    if (values[i] < -1 || values[i] > 100) {
      throw ApiError(422, "invalid_value",
                     "cell " + std::to_string(i) + " is " + std::to_string(values[i]) +
                         "; cells are -1 (unknown) or 0..100",
                     "data");
    }
  }
  try {
    return OccupancyGrid(width, height, resolution, origin, std::move(values));
  } catch (const std::invalid_argument& e) {
    throw ApiError(422, "invalid_map", e.what());
  }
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
