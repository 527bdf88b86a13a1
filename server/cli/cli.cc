#include "server/cli/cli.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>

#include "core/geometry/angle.h"
#include "core/graph/graph_error.h"
#include "core/graph/viewpoint_query.h"
#include "core/map/map_io.h"
#include "core/perception/query_prompt.h"
#include "db/db_error.h"
#include "db/graph_store.h"
#include "server/api/viewpoint_query_json.h"
#include "server/cli/cli_options.h"
#include "server/cli/dataset_command.h"
#include "server/cli/eval_command.h"
#include "server/cli/explore_command.h"
#include "server/cli/lattice_survey_run.h"
#include "server/cli/serve_command.h"
#include "server/cli/sim_robot_command.h"
#include "server/cli/version.h"
#include "server/service/graph_service.h"
#include "server/world/world_json.h"
#include "server/world/world_suite.h"
#include "server/world/world_writer.h"

namespace vlpg::server {
namespace {

// A file that cannot be queried (missing); the message says how to build one. Exit code 1.
class CommandError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The world and its graph opened for writing: `survey`.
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

Session open_session(const CliOptions& o) {
  World world = load_world(o.world);
  Perception perception = make_perception(o.perception, world.objects);
  std::shared_ptr<const Encoder> encoder = std::move(perception.encoder);
  GraphStore store = GraphStore::open(o.db);
  store.register_encoder(encoder->id(), encoder->dim(), perception.description);
  const SiteId site = store.ensure_site(world_site_name(o.world));
  const GraphId graph_id = store.ensure_graph(site, encoder->id());
  store.save_map(site, "map", world.map);
  PoseGraph graph = store.load_graph(graph_id, graph_options(o, *encoder));
  return {std::move(world), std::move(encoder), std::move(store), graph_id, std::move(graph)};
}

// The world and its graph read from an existing file, no writer opened: `query`, `demo`.
struct QueryGraph {
  World world;
  std::shared_ptr<const Encoder> encoder;
  PoseGraph graph;
};

// 'log_open': write the store's "opened" line (once per file and process).
QueryGraph open_for_query(const CliOptions& o, bool log_open) {
  if (!std::filesystem::exists(o.db)) {
    throw CommandError(o.db.string() +
                       ": no such graph file; build one with `vlpg-nav explore --db " +
                       o.db.string() + "` (or run `vlpg-nav demo`)");
  }
  World world = load_world(o.world);
  std::shared_ptr<const Encoder> encoder = make_perception(o.perception, world.objects).encoder;
  GraphStoreOptions store_options;
  store_options.log_open = log_open;
  GraphStore store = GraphStore::open_read_only(o.db, store_options);
  const PoseGraphOptions options = graph_options(o, *encoder);
  const std::optional<GraphId> id = store.find_graph(world_site_name(o.world), encoder->id());
  PoseGraph graph = id ? store.load_graph(*id, options) : PoseGraph(options);
  return {std::move(world), std::move(encoder), std::move(graph)};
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
  options.exploration.max_robot_time_s = o.max_sim_time_s;
  options.perception = o.perception;
  return run_explore(o.world, o.db, options, err);
}

void print_table(const std::string& object, const ViewpointQueryResult& r, std::ostream& out) {
  if (r.clusters.empty()) {
    double best = 0.0;
    for (const ScoredNode& n : r.top_k) best = std::max(best, n.probability);
    char line[96];
    std::snprintf(line, sizeof line, " (best p(object) %.3f among the top %zu)\n", best,
                  r.top_k.size());
    out << not_found_in_graph(object) << line;
    return;
  }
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

// Answers every object of 'o' as POST /api/v1/viewpoints does (same options, same JSON);
// returns how many were not found in the graph.
int query(const CliOptions& o, QueryGraph& g, std::ostream& out) {
  const ViewpointQueryOptions q =
      service_query_options(o.top_k, o.fov_range_m, o.cluster_eps, o.min_samples);
  ViewpointQuery viewpoint_query(g.world.map, q);
  const std::vector<float> other = g.encoder->encode_text(other_prompt());
  nlohmann::json results = nlohmann::json::array();
  int not_found = 0;
  for (const std::string& object : o.objects) {
    const std::vector<float> prompt = g.encoder->encode_text(object_prompt(object));
    const ViewpointQueryResult r = viewpoint_query.run(g.graph, {g.encoder->id(), prompt, other});
    if (r.clusters.empty()) ++not_found;
    if (o.json) {
      results.push_back(viewpoint_result_json(object, q.top_k, q.min_probability, r));
    } else {
      print_table(object, r, out);
    }
  }
  if (o.json) out << results.dump(2) << "\n";
  return not_found;
}

int run(const CliOptions& o, std::ostream& out, std::ostream& err) {
  if (o.command == "help") {
    out << cli_usage();
    return 0;
  }
  if (o.command == "version") {
    out << "vlpg-nav " << version() << "\n";
    return 0;
  }
  if (o.command == "world" && o.world_action == "suite") {
    const std::vector<SuiteWorld> worlds =
        generate_suite(o.first_seed, o.last_seed, o.out, WorldSuiteOptions{}, err);
    out << "world suite: wrote " << worlds.size() << " worlds into " << o.out.string()
        << " (suite.json lists them)\n";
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
  if (o.command == "survey") {
    Session s = open_session(o);
    build(o, s, err);
    return 0;
  }
  // query, demo: read-only; demo explores first when the file has no graph yet.
  bool opened = false;  // The store logs its "opened" line once per file.
  if (o.command == "demo" && !std::filesystem::exists(o.db)) {
    explore(o, err);
    opened = true;
  }
  QueryGraph g = open_for_query(o, !opened);
  if (o.command == "demo" && g.graph.size() == 0) {
    explore(o, err);
    g = open_for_query(o, false);
  }
  CliOptions q = o;
  if (q.objects.empty()) q.objects = {"stove", "tv", "cradle", "couch"};
  err << "graph: " << g.graph.size() << " nodes, encoder " << g.encoder->id() << "\n";
  const int not_found = query(q, g, out);
  // A demo shows what it finds; a query a script runs fails when an object is not found.
  return o.command == "query" && not_found > 0 ? 1 : 0;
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
    if (args.empty()) err << "\n" << cli_usage();
    return 2;
  } catch (const std::exception& e) {  // Typed errors name their values; report and fail.
    err << "vlpg-nav: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace vlpg::server
