#include "server/api/map_json.h"

#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "core/map/map_limits.h"
#include "server/http/api_error.h"
#include "server/http/base64.h"
#include "server/http/json_body.h"

namespace vlpg::server {
namespace {

using http::ApiError;
using nlohmann::json;

constexpr char kEncoding[] = "base64-int8";
constexpr std::int64_t kMaxInt = std::numeric_limits<int>::max();

}  // namespace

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

OccupancyGrid parse_map(const json& body, const std::string& path) {
  const auto at = [&path](const char* key) {
    return path.empty() ? std::string(key) : path + "." + key;
  };
  http::expect_object(body, path, {"width", "height", "resolution", "origin", "encoding", "data"});
  // The ranges are MapLimits' (one set for every way a map arrives), checked below.
  const int width =
      static_cast<int>(http::integer(http::required(body, "width", path), at("width"), 1, kMaxInt));
  const int height = static_cast<int>(
      http::integer(http::required(body, "height", path), at("height"), 1, kMaxInt));
  const double resolution =
      http::finite_number(http::required(body, "resolution", path), at("resolution"));
  const Pose2 origin = http::pose_value(http::required(body, "origin", path), at("origin"));
  if (const auto violation = check_map_limits(width, height, resolution, origin)) {
    throw ApiError(422, "invalid_map", violation->message, at(violation->field.c_str()));
  }
  if (const json* e = http::optional(body, "encoding");
      e && http::string_value(*e, at("encoding")) != kEncoding) {
    throw ApiError(422, "invalid_value", std::string("the only encoding is ") + kEncoding,
                   at("encoding"));
  }
  const auto bytes =
      http::base64_decode(http::string_value(http::required(body, "data", path), at("data")));
  if (!bytes) throw ApiError(422, "invalid_value", "data is not valid base64", at("data"));
  const std::size_t cells = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (bytes->size() != cells) {
    throw ApiError(422, "invalid_value",
                   "data holds " + std::to_string(bytes->size()) + " cells, width * height is " +
                       std::to_string(cells),
                   at("data"));
  }
  std::vector<std::int8_t> values(cells);
  for (std::size_t i = 0; i < cells; ++i) {
    values[i] = static_cast<std::int8_t>(static_cast<unsigned char>((*bytes)[i]));
    if (values[i] < -1 || values[i] > 100) {
      throw ApiError(422, "invalid_value",
                     "cell " + std::to_string(i) + " is " + std::to_string(values[i]) +
                         "; cells are -1 (unknown) or 0..100",
                     at("data"));
    }
  }
  try {
    return OccupancyGrid(width, height, resolution, origin, std::move(values));
  } catch (const std::invalid_argument& e) {
    throw ApiError(422, "invalid_map", e.what());
  }
}

}  // namespace vlpg::server
