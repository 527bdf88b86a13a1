#ifndef VLPG_SERVER_SERVICE_MISSION_SERVICE_OPTIONS_H_
#define VLPG_SERVER_SERVICE_MISSION_SERVICE_OPTIONS_H_

#include <cstddef>

#include "core/geometry/pose2.h"
#include "core/nav/exploration_options.h"
#include "core/nav/mission_options.h"
#include "core/sim/simulated_robot.h"

namespace vlpg::server {

struct MissionServiceOptions {
  double sim_rate = 1.0;  // Simulated seconds per wall second, > 0 (1: real time).
  // The same while the in-process simulated robot explores, > 0: a first start's exploration
  // of the house (600-900 s of robot time) is then watched live in about a minute.
  double exploration_sim_rate = 20.0;
  std::size_t queue_limit = 4;  // Missions that may wait behind the active one; more: 409.
  double frame_period_s = 0.2;  // Camera frames are streamed this often, robot time, s, > 0.
  double node_period_s = 1.0;   // Views offered to the VLPG while a mission runs, s; 0: off.
  int jpeg_quality = 70;        // Of the streamed frames, 1..100.
  Pose2 start{1.5, 6.2, 0.0};   // Where the simulated robot starts (the default world's start).
  // The controller (VLPG-Nav with the next-cluster fallback); its 'query' settings are the
  // ones each mission's VLPG query runs with.
  MissionOptions mission;
  SimulatedRobotOptions robot;  // The simulated robot, camera and detector.
  // Explorations (POST /api/v1/explorations, the first start's); its max_robot_time_s is the
  // cap of one that asks for none.
  ExplorationOptions exploration;

  // Throws std::invalid_argument naming the first field out of range.
  void validate() const;
};

}  // namespace vlpg::server

#endif  // VLPG_SERVER_SERVICE_MISSION_SERVICE_OPTIONS_H_
