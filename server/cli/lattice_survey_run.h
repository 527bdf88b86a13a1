#ifndef VLPG_SERVER_CLI_LATTICE_SURVEY_RUN_H_
#define VLPG_SERVER_CLI_LATTICE_SURVEY_RUN_H_

#include <functional>

#include "core/graph/pose_graph.h"
#include "core/sim/column_camera.h"
#include "core/sim/lattice_survey.h"
#include "core/sim/sim_encoder.h"
#include "core/sim/world.h"
#include "db/graph_store.h"

namespace vlpg::server {

struct SurveyStats {
  std::size_t viewpoints = 0;  // Candidate views taken.
  std::size_t inserted = 0;    // Views that were novel (eq. 2) and were persisted.
};

// Builds a graph from 'world' by a lattice survey: the simulated camera renders the view from
// every lattice pose (occlusion and z ranges respected), the simulated encoder embeds it, and
// novel views (eq. 2) go into 'graph' and are persisted to 'store' in batches, each batch
// acknowledged only once committed. Calls 'progress(done, total)' now and then.
SurveyStats survey_world(const World& world, const ColumnCamera& camera, const SimEncoder& encoder,
                         const LatticeSurveyOptions& lattice, GraphStore& store, GraphId graph_id,
                         PoseGraph& graph,
                         const std::function<void(std::size_t, std::size_t)>& progress);

}  // namespace vlpg::server

#endif  // VLPG_SERVER_CLI_LATTICE_SURVEY_RUN_H_
