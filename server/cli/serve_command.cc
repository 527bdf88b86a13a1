#include "server/cli/serve_command.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>
#include <utility>
#include <vector>

#include "core/map/map_io.h"
#include "core/perception/clip/clip_encoder.h"
#include "db/database.h"
#include "server/api/exploration_routes.h"
#include "server/api/mission_routes.h"
#include "server/api/robot_routes.h"
#include "server/api/serve_context.h"
#include "server/cli/explore_command.h"
#include "server/cli/startup_server.h"
#include "server/cli/version.h"
#include "server/foxglove/foxglove_endpoint.h"
#include "server/http/http_server.h"
#include "server/http/log_line_buffer.h"
#include "server/http/static_files.h"
#include "server/robot/remote_robot_driver.h"
#include "server/robot/ros2/ros2_robot_driver.h"
#include "server/robot/sim_robot_driver.h"
#include "server/service/async_view_sink.h"
#include "server/service/perception_wiring.h"
#include "server/service/ros2_serve_options.h"
#include "server/service/world_ground_truth.h"
#include "server/world/world_json.h"

namespace vlpg::server {
namespace {

constexpr std::uint64_t kViewEncoderSeed = 7;  // The simulated encoder's noise, as explore's.

http::HttpServerOptions server_options(const ServeOptions& o) {
  http::HttpServerOptions s;
  s.bind = o.bind;
  s.port = static_cast<unsigned short>(o.port);
  s.io_threads = o.io_threads;
  s.body_limit_bytes = o.body_limit_bytes;
  s.read_timeout = std::chrono::milliseconds(static_cast<long>(o.read_timeout_s * 1000.0));
  s.ws_read_message_max_bytes = o.ws_message_max_bytes;
  s.ws_idle_timeout = std::chrono::seconds(static_cast<long>(std::max(1.0, o.ws_idle_timeout_s)));
  s.allowed_hosts = o.allowed_hosts;
  s.allowed_origins = o.allowed_origins;
  return s;
}

void register_routes(http::Router& router, ServeContext& context,
                     const http::StaticFiles& static_files) {
  register_system_routes(router, context);
  register_graph_routes(router, context);
  register_viewpoint_routes(router, context);
  register_map_routes(router, context);
  router.set_fallback(
      [&static_files](const http::RouteRequest& r) { return static_files.serve(r.http.path); });
  router.set_internal_error_sink([&log = context.log](std::string_view what) {
    log.error("handler threw", {{"error", what}});
  });
}

MissionService::Hooks mission_hooks(GraphService& graph, ViewSink& views) {
  MissionService::Hooks hooks;
  hooks.query = [&graph](const std::string& object, const ViewpointQueryOptions& options) {
    return graph.query(object, options);
  };
  hooks.views = &views;
  hooks.graph_views = [&graph] {
    std::vector<Pose2> poses;
    for (const Node& node : graph.nodes(0, graph.size()).first) poses.push_back(node.pose);
    return poses;
  };
  hooks.with_store = [&graph](const std::function<void(MissionStore&)>& work) {
    graph.with_mission_store(work);
  };
  hooks.with_exploration_store = [&graph](const std::function<void(ExplorationStore&)>& work) {
    graph.with_exploration_store(work);
  };
  hooks.site = graph.site();
  return hooks;
}

// 'first_start': the graph is empty and serve explores it first; the in-process simulated robot
// then maps with its range sensor (its own map starts unknown, so it has frontiers), as a real
// robot without a map would. Otherwise it navigates in the world's map.
MissionServiceOptions mission_options(const ServeOptions& options, const GraphService& graph,
                                      bool first_start) {
  MissionServiceOptions m;
  m.robot.slam = first_start;
  // Its frames are painted for the encoder and detector that read pixels (CLIP) only; the
  // streamed frames and the one a mission ends on are rendered apart.
  m.robot.frame_pixels = graph.embeds_images();
  m.sim_rate = options.sim_rate;
  m.exploration_sim_rate = options.explore_sim_rate;
  m.queue_limit = static_cast<std::size_t>(options.mission_queue_limit);
  m.mission.next_cluster_fallback = options.next_cluster_fallback;
  m.mission.search_unknown = options.search_unknown;
  m.mission.query = graph.query_options();  // As POST /api/v1/viewpoints queries.
  m.start = resolve_start(graph.world().map, std::nullopt, m.robot.limits.radius_m);
  m.exploration.max_robot_time_s = options.explore_max_sim_time_s;
  return m;
}

// The robot missions drive: the ROS 2 robot behind 'ros2', whichever connects at
// /api/v1/robot with 'link', else the in-process simulator in the graph's world (detecting with
// the graph's frame detector, if any). 'graph' and 'ros2' must outlive the driver.
std::unique_ptr<robot::RobotDriver> mission_robot(const GraphService& graph,
                                                  const MissionServiceOptions& m,
                                                  robot::RobotLink* link,
                                                  robot::ros2::Ros2Link* ros2,
                                                  const robot::ros2::Ros2Options& ros2_options,
                                                  std::shared_ptr<DetectionWorker> detections) {
  // A ROS 2 robot's frames are detected by the graph's frame detector (CLIP) when there is one,
  // else its boxes come from its detections topic.
  if (ros2) {
    return std::make_unique<robot::ros2::Ros2RobotDriver>(*ros2, graph.world().map,
                                                          std::move(detections), ros2_options);
  }
  if (link) {
    return std::make_unique<robot::RemoteRobotDriver>(*link, graph.world().map,
                                                      std::move(detections));
  }
  return std::make_unique<robot::SimRobotDriver>(graph.world(), m.start, m.robot, m.sim_rate,
                                                 graph.frame_detector());
}

void register_mission_metrics(http::MetricsRegistry& metrics, MissionService& missions) {
  for (const MissionState state : kMissionStates) {
    const std::string name(to_string(state));
    metrics.gauge_callback(
        "vlpg_missions", "missions by state (stored)",
        [&missions, state] { return static_cast<double>(missions.state_counts()[state]); },
        {{"state", name}});
  }
  metrics.gauge_callback("vlpg_missions_queued", "missions waiting behind the running one",
                         [&missions] { return static_cast<double>(missions.queued()); });
}

// std::clog's lines (the explorer's store writes "vlpg db: opened ...") as JSON log lines while
// this lives, so that the log stays one JSON object per line.
class ClogToLog {
 public:
  explicit ClogToLog(http::JsonLog& log)
      : lines_(log, "library", std::chrono::milliseconds(0)), previous_(std::clog.rdbuf(&lines_)) {}
  ~ClogToLog() { std::clog.rdbuf(previous_); }
  ClogToLog(const ClogToLog&) = delete;
  ClogToLog& operator=(const ClogToLog&) = delete;

 private:
  http::LogLineBuffer lines_;
  std::streambuf* previous_;
};

// The graph of 'options' (empty on a first start); null (logged) when the world, the
// weights or the store's encoder make it unusable (exit code 2).
std::unique_ptr<GraphService> open_graph(const ServeOptions& options,
                                         const std::shared_ptr<http::StreamHub>& hub,
                                         http::JsonLog& log) {
  try {
    return GraphService::open(options, hub, log);
  } catch (const WorldFileError& e) {
    log.error("cannot load the world", {{"error", e.what()}});
  } catch (const MapIoError& e) {
    log.error("cannot load the world's map", {{"error", e.what()}});
  } catch (const EncoderMismatch& e) {
    log.error("the graph was built with another encoder", {{"error", e.what()}});
  } catch (const SafetensorsError& e) {
    log.error("cannot load the CLIP weights", {{"error", e.what()}});
  } catch (const ClipConfigError& e) {
    log.error("the CLIP weights do not make a CLIP model", {{"error", e.what()}});
  } catch (const ClipTokenizerError& e) {
    log.error("cannot load the CLIP vocabulary", {{"error", e.what()}});
  }
  return nullptr;
}

// The address to open: the bound one, or localhost for a wildcard bind.
// The startup server's listening socket between its stop() and the service's adopt(): closed if
// serve returns (or throws) before handing it over.
class OwnedListener {
 public:
  explicit OwnedListener(int fd) : fd_(fd) {}
  ~OwnedListener() {
    if (fd_ >= 0) ::close(fd_);
  }
  OwnedListener(const OwnedListener&) = delete;
  OwnedListener& operator=(const OwnedListener&) = delete;
  int release() { return std::exchange(fd_, -1); }

 private:
  int fd_;
};

std::string dashboard_url(const ServeOptions& options, unsigned short port) {
  std::string host = options.bind == "0.0.0.0" || options.bind == "::" ? "127.0.0.1" : options.bind;
  if (host.find(':') != std::string::npos) host = "[" + host + "]";
  return "http://" + host + ":" + std::to_string(port) + "/" +
         (options.token.empty() ? "" : "#token=<your VLPG_TOKEN>");
}

int serve(const ServeOptions& options, http::JsonLog& log) {
  const ClogToLog clog_lines(log);
  log.info("starting", {{"version", version()},
                        {"sqlite", Database::sqlite_version()},
                        {"db", options.db.string()},
                        {"world", options.world.string()},
                        {"web_root", options.web_root.string()},
                        {"auth", options.token.empty() ? "none" : "bearer"},
                        {"robot", options.robot},
                        {"perception", options.perception}});
  // Bind first: a busy port fails now, not after loading the graph (CLIP weights take seconds);
  // meanwhile /healthz answers 503 "starting". The service's server takes the port over below.
  http::HttpServerOptions http_options = server_options(options);
  StartupServer startup(http_options);
  http_options.port = startup.port();
  log.info("bound; opening the graph before serving", {{"port", startup.port()}});
  auto hub =
      std::make_shared<http::StreamHub>(http::StreamHubOptions{options.ws_event_queue_limit});
  const std::unique_ptr<GraphService> graph = open_graph(options, hub, log);
  if (!graph) return 2;
  // The service's server takes over the startup server's socket: a client that connects during
  // the handover waits in the kernel's queue rather than being refused.
  OwnedListener listener{startup.duplicate_listener()};
  if (startup.stop()) {  // SIGINT or SIGTERM while the graph was being built.
    log.info("stopped", {{"checkpointed", graph->checkpoint()}, {"nodes", graph->size()}});
    return 0;
  }
  const GraphSummary summary = graph->summary();
  log.info("graph loaded", {{"site", summary.site},
                            {"encoder", summary.encoder_id},
                            {"nodes", summary.nodes},
                            {"edges", summary.edges}});
  // Before the missions and the server, so it outlives their publishes and sessions.
  const auto foxglove = foxglove::make_foxglove_bridge(options, *graph, log);
  hub->add_observer(foxglove);
  http::MetricsRegistry metrics;
  ServeContext context{options, log, metrics, hub, *graph, {}};
  http::Router router(options.token);
  const http::StaticFiles static_files(options.web_root);
  register_routes(router, context, static_files);
  // "remote": missions drive whichever robot connects at /api/v1/robot (README "Robot link").
  std::unique_ptr<robot::RobotLink> link;
  if (options.robot == "remote") link = std::make_unique<robot::RobotLink>();
  // "ros2": missions drive the ROS 2 robot behind foxglove_bridge (docs/ros2.md).
  const robot::ros2::Ros2Options ros2 = ros2_options(options);
  std::unique_ptr<robot::ros2::Ros2Link> ros2_link;
  if (options.robot == "ros2") ros2_link = std::make_unique<robot::ros2::Ros2Link>(ros2, log);
  const bool first_start = options.explore_on_empty && graph->size() == 0;
  const MissionServiceOptions mission = mission_options(options, *graph, first_start);
  // Every robot's frames, with every encoder, grow the graph while it works: embedded on the
  // sink's own thread (never in a control cycle); a mission's views retire the stored views
  // that showed its object where it no longer is.
  const auto views =
      std::make_shared<AsyncViewSink>(*graph, graph->frame_embedding(kViewEncoderSeed), log);
  register_view_sink_metrics(metrics, views);
  // The world is the simulator's, and the truth of a simulated remote robot that reports its
  // true pose; a real robot reports none, so nothing is scored.
  // The graph's frame detector on a remote or ROS 2 robot's frames, on its own thread.
  std::shared_ptr<DetectionWorker> detections = make_detection_worker(*graph, options);
  if (detections) register_detection_metrics(metrics, detections);
  MissionService missions(
      mission_robot(*graph, mission, link.get(), ros2_link.get(), ros2, detections),
      mission_hooks(*graph, *views), hub, log, mission,
      std::make_unique<WorldGroundTruth>(graph->world(), mission.robot.camera));
  register_mission_routes(router, missions);
  register_exploration_routes(router, missions);
  register_robot_routes(router, missions, link.get(), ros2_link.get());
  register_mission_metrics(metrics, missions);
  context.shutdown_hooks.push_back([&missions](std::string_view reason) {
    missions.shutdown("service shutting down (" + std::string(reason) + ")");
  });
  if (first_start) {
    // Served meanwhile: the dashboard shows it live and missions queue behind it. A remote
    // robot's waits queued until the robot connects.
    const ExplorationTicket first =
        missions.explore({options.explore_max_sim_time_s, std::nullopt}, true);
    log.info("graph is empty; exploring with the robot to build it",
             {{"exploration_id", first.row.id}, {"robot", options.robot}});
  }

  http::HttpServer server(http_options, router, metrics, hub, log);
  foxglove::add_foxglove_endpoint(server, foxglove, options);
  if (link) {
    http::WsConnectionOptions robot_options = robot::robot_connection_options();
    robot_options.read_message_max_bytes = options.robot_message_max_bytes;
    robot_options.idle_timeout =
        std::chrono::seconds(static_cast<long>(std::max(1.0, options.robot_timeout_s)));
    register_robot_link(server, metrics, *link, log, robot_options);
  }
  if (ros2_link) ros2_link->start();
  const unsigned short port = server.adopt(listener.release());
  log.info("listening",
           {{"bind", options.bind}, {"port", port}, {"io_threads", options.io_threads}});
  log.info("open the dashboard", {{"url", dashboard_url(options, port)}});
  server.run([&context](std::string_view reason) {
    for (const auto& hook : context.shutdown_hooks) hook(reason);
  });
  const bool checkpointed = graph->checkpoint();
  log.info("stopped", {{"checkpointed", checkpointed}, {"nodes", graph->size()}});
  return 0;
}

}  // namespace

int run_serve(std::span<const std::string> args, std::ostream& out, std::ostream& err) {
  if (std::find(args.begin(), args.end(), "--help") != args.end()) {
    out << serve_usage();
    return 0;
  }
  ServeOptions options;
  try {
    options = resolve_serve_options(args, vlpg_environment());
  } catch (const ServeConfigError& e) {
    err << "vlpg-nav serve: " << e.what() << "\n";
    return 2;
  }
  http::JsonLog log(err);
  try {
    return serve(options, log);
  } catch (const std::exception& e) {  // Store or port unusable: typed errors name the values.
    log.error("cannot serve", {{"error", e.what()}});
    return 1;
  }
}

}  // namespace vlpg::server
