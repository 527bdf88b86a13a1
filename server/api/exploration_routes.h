#ifndef VLPG_SERVER_API_EXPLORATION_ROUTES_H_
#define VLPG_SERVER_API_EXPLORATION_ROUTES_H_

#include "server/http/router.h"
#include "server/service/mission_service.h"

namespace vlpg::server {

// /api/v1/explorations... (docs/api.md, "Explorations"): explorations queue with the missions
// on the one robot; 'activities' must outlive the router.
void register_exploration_routes(http::Router& router, MissionService& activities);

}  // namespace vlpg::server

#endif  // VLPG_SERVER_API_EXPLORATION_ROUTES_H_
