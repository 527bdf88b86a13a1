#ifndef VLPG_SERVER_API_MISSION_ROUTES_H_
#define VLPG_SERVER_API_MISSION_ROUTES_H_

#include "server/http/router.h"
#include "server/service/mission_service.h"

namespace vlpg::server {

// /api/v1/missions..., /api/v1/events (README "API"); 'missions' must outlive the router.
void register_mission_routes(http::Router& router, MissionService& missions);

}  // namespace vlpg::server

#endif  // VLPG_SERVER_API_MISSION_ROUTES_H_
