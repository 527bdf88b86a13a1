// Map JSON (server/api/map_json): PUT /api/v1/map's body and the robot link's "map" message.
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "server/api/map_json.h"
#include "server/http/api_error.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace http = vlpg::server::http;
  const nlohmann::json body =
      nlohmann::json::parse(vlpg::fuzz::as_text(data, size), nullptr, false);
  if (body.is_discarded()) return 0;  // The JSON parser's own input; json_body covers it.
  try {
    const vlpg::OccupancyGrid grid = vlpg::server::parse_map(body, "map");
    // What was accepted is served back by GET /api/v1/map and must parse to the same grid.
    const vlpg::OccupancyGrid again =
        vlpg::server::parse_map(nlohmann::json::parse(vlpg::server::map_json(grid).dump()));
    vlpg::fuzz::check(again.width() == grid.width() && again.height() == grid.height() &&
                          again.resolution() == grid.resolution() && again.data() == grid.data() &&
                          again.origin().x == grid.origin().x &&
                          again.origin().y == grid.origin().y &&
                          again.origin().theta == grid.origin().theta,
                      "map_json(parse_map(body)) parses to the same grid");
  } catch (const http::ApiError& e) {
    vlpg::fuzz::check(vlpg::fuzz::well_formed(http::error_response(e)),
                      "an invalid map gets a well-formed error");
  }
  return 0;
}
