#ifndef VLPG_SERVER_API_EXPLORATION_JSON_H_
#define VLPG_SERVER_API_EXPLORATION_JSON_H_

#include <nlohmann/json.hpp>

#include "core/nav/exploration_progress.h"
#include "core/nav/exploration_result.h"
#include "db/exploration_store.h"
#include "server/service/exploration_bounds.h"

namespace vlpg::server {

// The JSON shapes of explorations on REST and the stream (docs/api.md, "Explorations").
// {"max_robot_time_s": number > 0, "max_area_m2": number > 0}, both optional, nothing else.
// Throws http::ApiError 400 naming the field otherwise.
ExplorationBounds exploration_bounds(const nlohmann::json& body);
nlohmann::json bounds_json(const ExplorationBounds& bounds);
// {"robot_time_s","explored_m2","seen_fraction","nodes_added","frontiers_left"}.
nlohmann::json exploration_progress_json(const ExplorationProgress& progress,
                                         std::int64_t nodes_added);
// "no_reachable_frontier", "max_robot_time", "stopped_by_view", "canceled".
const char* to_string(ExplorationStop stop);
// A stored exploration: its row with bounds, progress and result parsed, stamps null until set.
nlohmann::json exploration_json(const ExplorationRow& row);

}  // namespace vlpg::server

#endif  // VLPG_SERVER_API_EXPLORATION_JSON_H_
