#include "server/api/activity_page.h"

#include <cstdint>
#include <string>

#include "server/http/api_error.h"
#include "server/http/json_body.h"

namespace vlpg::server {
namespace {

constexpr int kMaxPage = 1000;

}  // namespace

ActivityPage activity_page(const http::RouteRequest& request) {
  ActivityPage page;
  if (const std::string* s = request.query("state")) {
    page.state = mission_state_named(*s);
    if (!page.state) {
      throw http::ApiError(400, "invalid_value", "unknown state '" + *s + "'", "state");
    }
  }
  page.limit = static_cast<int>(http::query_integer(request, "limit", 50, 1, kMaxPage));
  page.before = http::query_integer(request, "before", 0, 0, INT64_MAX);
  return page;
}

}  // namespace vlpg::server
