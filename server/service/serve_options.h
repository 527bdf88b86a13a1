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

namespace vlpg::server {

// A `vlpg-nav serve` configuration that cannot be used (exit code 2); the message names the
// source (flag, variable or file) and the key.
class ServeConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Every setting of `vlpg-nav serve`. The defaults here are the built-in layer; a config file,
// the environment and the flags override them in that order (README "Service configuration").
struct ServeOptions {
  std::string bind = "127.0.0.1";            // Listening address; non-loopback requires 'token'.
  int port = 8080;                           // TCP port, 0..65535; 0 picks a free one (logged).
  std::filesystem::path db = "vlpg.sqlite";  // SQLite file of the graph.
  std::filesystem::path world = "server/worlds/two_bedroom_house";  // Simulated world folder.
  std::filesystem::path web_root = "web";                           // Static files served at "/".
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
  double sim_rate = 1.0;        // Simulated robot seconds per wall second, > 0 (1: real time).
  int mission_queue_limit = 4;  // Missions that may wait behind the running one, >= 0.
  bool next_cluster_fallback = true;  // Missions try the next-ranked cluster (ours), or not.
  // "sim": the simulated concept encoder and detector; "clip": CLIP (graph, queries and the
  // simulated robot's detections on its frames). Config key "encoder" is its older name.
  std::string perception = "sim";
  std::filesystem::path clip_weights;  // perception=clip: .safetensors; empty: shipped sim_clip.
  std::filesystem::path clip_vocab;    // perception=clip: BPE merges list; empty: shipped.
  int clip_threads = 1;                // encoder=clip: threads of one forward pass, 1..64.
  int clip_text_heads = 0;    // encoder=clip: text attention heads; 0: width / 64 (openai's rule).
  std::string robot = "sim";  // "sim": the in-process simulated robot; "remote": the robot link.
  double robot_timeout_s = 5.0;  // A remote robot silent (pings included) this long is gone, > 0.
  std::size_t robot_message_max_bytes = 4 << 20;  // Largest robot-link message, >= 1024.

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
