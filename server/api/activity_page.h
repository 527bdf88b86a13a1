#ifndef VLPG_SERVER_API_ACTIVITY_PAGE_H_
#define VLPG_SERVER_API_ACTIVITY_PAGE_H_

#include <cstdint>
#include <optional>

#include "core/nav/mission_types.h"
#include "server/http/router.h"

namespace vlpg::server {

// The query of a list of activities (missions, explorations): ?state=&limit=50&before=ID.
struct ActivityPage {
  std::optional<MissionState> state;  // Only this state; unset: any.
  int limit = 50;                     // Rows, 1..1000.
  std::int64_t before = 0;            // Ids below this one; 0: from the newest.
};

// Throws http::ApiError 400 naming the parameter for an unknown state or a bad number.
ActivityPage activity_page(const http::RouteRequest& request);

}  // namespace vlpg::server

#endif  // VLPG_SERVER_API_ACTIVITY_PAGE_H_
