#include "server/cli/cli.h"

#include <chrono>
#include <cstdio>
#include <iomanip>
#include <memory>
#include <nlohmann/json.hpp>

#include "core/geometry/angle.h"
#include "core/graph/graph_error.h"
#include "core/graph/viewpoint_query.h"
#include "core/map/map_io.h"
#include "core/perception/query_prompt.h"
#include "db/db_error.h"
#include "db/graph_store.h"
#include "server/api/scored_node_json.h"
#include "server/cli/cli_options.h"
#include "server/cli/dataset_command.h"
#include "server/cli/eval_command.h"
#include "server/cli/explore_command.h"
#include "server/cli/lattice_survey_run.h"
#include "server/cli/serve_command.h"
#include "server/cli/sim_robot_command.h"
#include "server/cli/version.h"
#include "server/world/world_json.h"
#include "server/world/world_writer.h"

namespace vlpg::server {
namespace {

struct Session {
  World world;
  std::shared_ptr<const Encoder> encoder;  // Encoders are not movable (they own their space).
  GraphStore store;
  GraphId graph_id;
  PoseGraph graph;
};

PoseGraphOptions graph_options(const CliOptions& o, const Encoder& encoder) {
  PoseGraphOptions g;
  g.encoder_id = encoder.id();
  g.dim = encoder.dim();
  g.novelty_eps = o.novelty_eps;
  return g;
}

FovOptions fov_options(const CliOptions& o) {
  FovOptions f;
  f.max_range_m = o.fov_range_m;
  return f;
}

Session open_session(const CliOptions& o) {
  World world = load_world(o.world);
  Perception perception = make_perception(o.perception, world.objects);
  std::shared_ptr<const Encoder> encoder = std::move(perception.encoder);
  GraphStore store = GraphStore::open(o.db);
  store.register_encoder(encoder->id(), encoder->dim(), perception.description);
  const SiteId site = store.ensure_site(o.world.filename().string());
  const GraphId graph_id = store.ensure_graph(site, encoder->id());
  store.save_map(site, "map", world.map);
  PoseGraph graph = store.load_graph(graph_id, graph_options(o, *encoder));
  return {std::move(world), std::move(encoder), std::move(store), graph_id, std::move(graph)};
}

void build(const CliOptions& o, Session& s, std::ostream& err) {
  const auto* sim_encoder = dynamic_cast<const SimEncoder*>(s.encoder.get());
  if (sim_encoder == nullptr) {
    throw UsageError("survey: the lattice survey embeds camera views; use --perception sim");
  }
  LatticeSurveyOptions lattice;
  lattice.spacing_m = o.spacing_m;
  const auto start = std::chrono::steady_clock::now();
  CameraOptions camera;
  camera.max_range_m = o.fov_range_m;
  const ColumnCamera column_camera(s.world, camera);
  const SurveyStats stats =
      survey_world(s.world, column_camera, *sim_encoder, lattice, s.store, s.graph_id, s.graph,
                   [&err](std::size_t done, std::size_t total) {
                     err << "\rsurvey: " << done << "/" << total << " views ("
                         << (100 * done / total) << "%)" << std::flush;
                   });
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  err << "\nsurvey: " << stats.inserted << " of " << stats.viewpoints << " views were novel (eps "
      << o.novelty_eps << "); graph has " << s.graph.size() << " nodes, persisted in "
      << o.db.string() << " (" << std::fixed << std::setprecision(1) << seconds << " s)\n";
}

int explore(const CliOptions& o, std::ostream& err) {
  ExploreCommandOptions options;
  options.start = o.start;
  options.novelty_eps = o.novelty_eps;
  options.exploration.max_sim_time_s = o.max_sim_time_s;
  options.perception = o.perception;
  return run_explore(o.world, o.db, options, err);
}

nlohmann::json to_json(const std::string& object, const ViewpointQueryResult& r) {
  nlohmann::json clusters = nlohmann::json::array();
  for (const ViewpointCluster& c : r.clusters) {
    nlohmann::json members = nlohmann::json::array();
    for (const ScoredNode& m : c.members) members.push_back(m.id);
    clusters.push_back({{"best_viewpoint", scored_node_json(c.best)},
                        {"confidence", c.confidence},
                        {"overlap_m2", c.overlap_m2},
                        {"members", members}});
  }
  nlohmann::json noise = nlohmann::json::array();
  for (const ScoredNode& n : r.noise) noise.push_back(scored_node_json(n));
  return {{"object", object}, {"clusters", clusters}, {"noise", noise}};
}

void print_table(const std::string& object, const ViewpointQueryResult& r, std::ostream& out) {
  out << "\"" << object << "\": " << r.clusters.size() << " cluster(s), " << r.noise.size()
      << " noise node(s) among the top " << r.top_k.size() << "\n";
  out << "  rank  size  confidence  best viewpoint x, y [m], heading [deg]  overlap [m2]"
         "  p(object)\n";
  int rank = 1;
  for (const ViewpointCluster& c : r.clusters) {
    char line[160];
    std::snprintf(line, sizeof line,
                  "  %4d  %4zu  %10.3f  %8.2f %7.2f %8.1f              %8.2f  %9.3f\n", rank++,
                  c.members.size(), c.confidence, c.best.pose.x, c.best.pose.y,
                  rad_to_deg(c.best.pose.theta), c.overlap_m2, c.best.probability);
    out << line;
  }
}

void query(const CliOptions& o, Session& s, std::ostream& out) {
  ViewpointQueryOptions q;
  q.top_k = o.top_k;
  q.fov = fov_options(o);
  q.dbscan = {o.cluster_eps, o.min_samples};
  ViewpointQuery viewpoint_query(s.world.map, q);
  const std::vector<float> other = s.encoder->encode_text(other_prompt());
  nlohmann::json results = nlohmann::json::array();
  for (const std::string& object : o.objects) {
    const std::vector<float> prompt = s.encoder->encode_text(object_prompt(object));
    const ViewpointQueryResult r = viewpoint_query.run(s.graph, {s.encoder->id(), prompt, other});
    if (o.json) {
      results.push_back(to_json(object, r));
    } else {
      print_table(object, r, out);
    }
  }
  if (o.json) out << results.dump(2) << "\n";
}

int run(const CliOptions& o, std::ostream& out, std::ostream& err) {
  if (o.command == "help") {
    out << cli_usage();
    out << "  vlpg-nav serve [--config FILE] [--KEY VALUE]...  the REST/WebSocket service (serve "
           "--help)\n";
    out << "  vlpg-nav eval [--world DIR] [--methods all|LIST] [--episodes N] ...  the paper's "
           "evaluation (eval --help)\n";
    out << "  vlpg-nav sim-robot --connect ws://HOST:PORT/api/v1/robot ...  the simulated robot "
           "as its own process on the robot link (sim-robot --help)\n";
    out << "  vlpg-nav dataset render --out DIR [--world DIR] [--frames N] ...  frames with their "
           "ground truth (dataset --help)\n";
    return 0;
  }
  if (o.command == "version") {
    out << "vlpg-nav " << version() << "\n";
    return 0;
  }
  if (o.command == "world") {
    const World world = generate_world(o.spec, o.out);
    out << "world: wrote " << o.out.string() << " (" << world.map.width() << " x "
        << world.map.height() << " cells, " << world.objects.size() << " objects) from "
        << o.spec.string() << "\n";
    return 0;
  }
  if (o.command == "explore") return explore(o, err);
  auto s = std::make_unique<Session>(open_session(o));
  if (o.command == "survey") {
    build(o, *s, err);
    return 0;
  }
  if (o.command == "demo" && s->graph.size() == 0) {
    s.reset();  // The explorer opens the file's single writer itself.
    explore(o, err);
    s = std::make_unique<Session>(open_session(o));
  }
  CliOptions q = o;
  if (q.objects.empty()) q.objects = {"stove", "tv", "cradle", "couch"};
  err << "graph: " << s->graph.size() << " nodes, encoder " << s->encoder->id() << "\n";
  query(q, *s, out);
  return 0;
}

}  // namespace

int run_cli(std::span<const std::string> args, std::ostream& out, std::ostream& err) {
  try {
    if (!args.empty() && args[0] == "serve") return run_serve(args.subspan(1), out, err);
    if (!args.empty() && args[0] == "eval") return run_eval_cli(args.subspan(1), out, err);
    if (!args.empty() && args[0] == "sim-robot") return run_sim_robot(args.subspan(1), out, err);
    if (!args.empty() && args[0] == "dataset") return run_dataset_cli(args.subspan(1), out, err);
    return run(parse_cli(args), out, err);
  } catch (const UsageError& e) {
    err << "vlpg-nav: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {  // Typed errors name their values; report and fail.
    err << "vlpg-nav: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace vlpg::server
