#ifndef VLPG_CORE_NAV_EXPLORATION_H_
#define VLPG_CORE_NAV_EXPLORATION_H_

#include "core/geometry/pose2.h"
#include "core/nav/exploration_callbacks.h"
#include "core/nav/exploration_options.h"
#include "core/nav/exploration_result.h"
#include "core/perception/encoder.h"
#include "core/sim/world.h"

namespace vlpg {

// Explores 'world' with the simulated robot from 'start' and offers the VLPG its views
// (paper Sec. III-A). Frontier-based exploration (Yamauchi, CIRA 1997): a 360-degree range
// sensor on the true map builds the known map; the robot drives to the nearest reachable
// frontier (path length over the known map's costmap, unknown lethal) along a Theta* path with
// the waypoint follower, re-planning every replan period, and moves on when the frontier is seen,
// its goal reached, or the goal is unreachable or stuck (then given up, i.e. blacklisted). Every
// node period the camera's view from the true pose is encoded by 'encoder' (a SimEncoder embeds
// the view, any other encoder the rendered frame; not at all without callbacks.on_node) and
// handed to callbacks.on_node with the estimated pose. Stops when no reachable frontier is left or
// at max_sim_time_s. Throws std::invalid_argument for bad 'options' or a 'start' in collision.
ExplorationResult explore(const World& world, const Pose2& start, const Encoder& encoder,
                          const ExplorationOptions& options,
                          const ExplorationCallbacks& callbacks = {});

}  // namespace vlpg

#endif  // VLPG_CORE_NAV_EXPLORATION_H_
