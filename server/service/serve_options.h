#ifndef VLPG_SERVER_SERVICE_SERVE_OPTIONS_H_
#define VLPG_SERVER_SERVICE_SERVE_OPTIONS_H_

#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "server/service/install_paths.h"

namespace vlpg::server {

// The SQLite file every command uses without --db (serve, demo, explore, survey, query).
inline constexpr char kDefaultDbFile[] = "vlpg.sqlite";

// A `vlpg-nav serve` configuration that cannot be used (exit code 2); the message names the
// source (flag, variable or file) and the key.
class ServeConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Every setting of `vlpg-nav serve`. The defaults here are the built-in layer; a config file,
// the environment and the flags override them in that order (README "Service configuration").
struct ServeOptions {
  std::string bind = "127.0.0.1";             // Listening address; non-loopback requires 'token'.
  int port = 8080;                            // TCP port, 0..65535; 0 picks a free one (logged).
  std::filesystem::path db = kDefaultDbFile;  // SQLite file of the graph.
  // Simulated world folder and the static files served at "/": by default those that ship with
  // the executable (install_paths.h), so it serves from any working folder.
  std::filesystem::path world = default_world_dir();
  std::filesystem::path web_root = default_web_root();
  std::string token;  // Bearer token for mutating endpoints; empty = none (loopback only).
  // Host names requests may carry in Host besides localhost and the loopback and bound
  // addresses (e.g. "robot.local"); others get 403 (DNS rebinding). Empty: those only.
  std::vector<std::string> allowed_hosts;
  // Origins besides the service's own whose pages may send mutating requests and open the
  // WebSockets (e.g. "https://app.foxglove.dev"); others get 403. Empty: the own only.
  std::vector<std::string> allowed_origins;
  int io_threads = 2;                       // I/O threads, 1..256.
  std::size_t body_limit_bytes = 1 << 20;   // Larger request bodies get 413, >= 1.
  double read_timeout_s = 30.0;             // Per request (header + body) and keep-alive idle, > 0.
  std::size_t ws_event_queue_limit = 1024;  // Unsent sequenced stream messages per client, >= 1.
  std::size_t ws_message_max_bytes = 65536;  // Largest stream client message, >= 64.
  double ws_idle_timeout_s = 60.0;           // A silent stream client is closed after this, > 0.
  int top_k = 20;                            // Default k of POST /api/v1/viewpoints, 1..max_k.
  int max_k = 500;                           // Largest k a request may ask for, >= 1.
  double novelty_eps = 0.995;                // Paper eq. 2 threshold for POSTed nodes, (0, 1].
  double fov_range_m = 4.0;                  // Camera range of the best-guess FOVs, > 0.
  double cluster_eps = 0.75;                 // DBSCAN eps on (x, y, cos t, sin t), > 0.
  int min_samples = 3;                       // DBSCAN min_samples (the point included), >= 1.
  bool explore_on_empty = true;              // Explore the world when the graph is empty.
  double explore_max_sim_time_s = 1800.0;    // Robot-time cap of that exploration, s, > 0.
  double sim_rate = 1.0;           // Simulated robot seconds per wall second, > 0 (1: real time).
  double explore_sim_rate = 20.0;  // The same while the in-process robot explores, > 0.
  // Graph upkeep: a mission's view in which its object is absent retires the stored views that
  // showed the object there (StaleViewOptions, docs/robot_link.md); off: views are only added.
  bool retire_stale_views = true;
  int mission_queue_limit = 4;        // Missions that may wait behind the running one, >= 0.
  bool next_cluster_fallback = true;  // Missions try the next-ranked cluster (ours), or not.
  // Missions for an object the graph does not know search for it where the graph has no views
  // (MissionOptions::search_unknown), or abort at once as the paper's method does.
  bool search_unknown = true;
  // "sim": the simulated concept encoder and detector; "clip": CLIP (graph, queries and the
  // simulated robot's detections on its frames). Config key "encoder" is its older name.
  std::string perception = "sim";
  std::filesystem::path clip_weights;  // perception=clip: .safetensors; empty: shipped sim_clip.
  std::filesystem::path clip_vocab;    // perception=clip: BPE merges list; empty: shipped.
  int clip_threads = 1;                // encoder=clip: threads of one forward pass, 1..64.
  int clip_text_heads = 0;  // encoder=clip: text attention heads; 0: width / 64 (openai's rule).
  // Detections of a remote or ROS 2 robot's frames per second of robot time at most, >= 0;
  // 0: as fast as the detector goes (perception=clip; docs/robot_link.md).
  double detection_rate_hz = 0.0;
  // "sim": the in-process simulated robot; "remote": the robot link; "ros2": a ROS 2 robot
  // through foxglove_bridge at ros2_bridge (docs/ros2.md).
  std::string robot = "sim";
  double robot_timeout_s = 5.0;  // A remote robot silent (pings included) this long is gone, > 0.
  std::size_t robot_message_max_bytes = 4 << 20;  // Largest robot-link message, >= 1024.
  // robot=ros2: foxglove_bridge's address and the robot's topics and frames (ROS defaults; the
  // meaning and defaults of each: Ros2Options, server/robot/ros2/ros2_options.h).
  std::string ros2_bridge = "ws://127.0.0.1:8765";
  std::string ros2_odom_topic = "/odom";
  std::string ros2_tf_topic = "/tf";
  std::string ros2_tf_static_topic = "/tf_static";
  std::string ros2_map_topic = "/map";
  std::string ros2_camera_topic = "/camera/image_raw/compressed";
  std::string ros2_camera_info_topic = "/camera/camera_info";  // "" for none.
  std::string ros2_cmd_vel_topic = "/cmd_vel";
  std::string ros2_goal_topic = "/goal_pose";
  std::string ros2_detections_topic;  // "" for none: the service's detector runs.
  std::string ros2_map_frame = "map";
  std::string ros2_odom_frame = "odom";
  std::string ros2_base_frame = "base_link";
  std::string ros2_control = "auto";  // auto, cmd_vel or goal_pose.
  double ros2_odom_timeout_s = 1.0;   // No odometry this long stops missions, s, > 0.
  double ros2_tf_timeout_s = 2.0;     // A map -> odom transform this stale stops them, s, > 0.

  // Throws ServeConfigError naming the first invalid field, including a non-loopback 'bind'
  // without a token.
  void validate() const;
};

// The sources of one configuration: the flags after `serve`, the environment and the files
// they name. Precedence: defaults < --config FILE (or VLPG_CONFIG) < VLPG_* variables < flags.
// Unknown flags and config keys are errors; only the documented VLPG_* variables are read.
// 'env' maps variable names to values.
ServeOptions resolve_serve_options(std::span<const std::string> args,
                                   const std::map<std::string, std::string>& env);

// The process environment's VLPG_* variables.
std::map<std::string, std::string> vlpg_environment();

// The table of settings for `vlpg-nav serve --help`: key, flag, variable, default, meaning.
std::string serve_usage();

}  // namespace vlpg::server

#endif  // VLPG_SERVER_SERVICE_SERVE_OPTIONS_H_
