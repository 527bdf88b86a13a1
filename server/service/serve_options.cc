#include "server/service/serve_options.h"

#include <algorithm>
#include <boost/asio/ip/address.hpp>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "server/http/origin_policy.h"
#include "server/service/ros2_serve_options.h"

extern char** environ;

namespace vlpg::server {
namespace {

using Json = nlohmann::json;

// One setting: its config key (flag --key-with-dashes, variable VLPG_KEY) and how to set it.
struct Setting {
  std::string key;
  std::string help;
  std::function<void(ServeOptions&, const Json&, const std::string&)> from_json;
  std::function<void(ServeOptions&, const std::string&, const std::string&)> from_text;
  std::function<std::string(const ServeOptions&)> show;
};

std::string flag_of(const std::string& key) {
  std::string f = "--" + key;
  std::replace(f.begin(), f.end(), '_', '-');
  return f;
}

std::string env_of(const std::string& key) {
  std::string e = "VLPG_" + key;
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::toupper(c); });
  return e;
}

[[noreturn]] void fail(const std::string& source, const std::string& message) {
  throw ServeConfigError(source + ": " + message);
}

template <typename T>
T parse_integer(const std::string& text, const std::string& source) {
  T value{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty()) {
    fail(source, "expected an integer, got '" + text + "'");
  }
  return value;
}

double parse_real(const std::string& text, const std::string& source) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value)) {
    fail(source, "expected a finite number, got '" + text + "'");
  }
  return value;
}

template <typename T>
Setting integer(std::string key, T ServeOptions::*member, std::string help) {
  return {key, std::move(help),
          [member](ServeOptions& o, const Json& j, const std::string& source) {
            if (!j.is_number_integer()) fail(source, "expected an integer, got " + j.dump());
            if (std::is_unsigned_v<T> && j.is_number_integer() && !j.is_number_unsigned()) {
              fail(source, "expected a non-negative integer, got " + j.dump());
            }
            o.*member = j.get<T>();
          },
          [member](ServeOptions& o, const std::string& text, const std::string& source) {
            o.*member = parse_integer<T>(text, source);
          },
          [member](const ServeOptions& o) { return std::to_string(o.*member); }};
}

Setting real(std::string key, double ServeOptions::*member, std::string help) {
  return {key, std::move(help),
          [member](ServeOptions& o, const Json& j, const std::string& source) {
            if (!j.is_number()) fail(source, "expected a number, got " + j.dump());
            o.*member = j.get<double>();
          },
          [member](ServeOptions& o, const std::string& text, const std::string& source) {
            o.*member = parse_real(text, source);
          },
          [member](const ServeOptions& o) {
            std::ostringstream s;
            s << o.*member;
            return s.str();
          }};
}

Setting boolean(std::string key, bool ServeOptions::*member, std::string help) {
  return {key, std::move(help),
          [member](ServeOptions& o, const Json& j, const std::string& source) {
            if (!j.is_boolean()) fail(source, "expected true or false, got " + j.dump());
            o.*member = j.get<bool>();
          },
          [member](ServeOptions& o, const std::string& text, const std::string& source) {
            if (text == "true" || text == "1") {
              o.*member = true;
            } else if (text == "false" || text == "0") {
              o.*member = false;
            } else {
              fail(source, "expected true, false, 1 or 0, got '" + text + "'");
            }
          },
          [member](const ServeOptions& o) { return std::string(o.*member ? "true" : "false"); }};
}

std::string as_text(const std::string& s) { return s; }
std::string as_text(const std::filesystem::path& p) { return p.string(); }

template <typename T>  // std::string or std::filesystem::path.
Setting text(std::string key, T ServeOptions::*member, std::string help, bool secret = false) {
  return {key, std::move(help),
          [member](ServeOptions& o, const Json& j, const std::string& source) {
            if (!j.is_string()) fail(source, "expected a string, got " + j.dump());
            o.*member = j.get<std::string>();
          },
          [member](ServeOptions& o, const std::string& value, const std::string&) {
            o.*member = value;
          },
          [member, secret](const ServeOptions& o) {
            const std::string v = as_text(o.*member);
            return secret && !v.empty() ? std::string("(set)") : v;
          }};
}

// A list of strings: a JSON array in a config file, comma-separated in a flag or variable.
Setting text_list(std::string key, std::vector<std::string> ServeOptions::*member,
                  std::string help) {
  return {key, std::move(help),
          [member](ServeOptions& o, const Json& j, const std::string& source) {
            if (!j.is_array()) fail(source, "expected an array of strings, got " + j.dump());
            std::vector<std::string> values;
            for (const Json& v : j) {
              if (!v.is_string()) fail(source, "expected an array of strings, got " + j.dump());
              values.push_back(v.get<std::string>());
            }
            o.*member = std::move(values);
          },
          [member](ServeOptions& o, const std::string& text, const std::string&) {
            std::vector<std::string> values;
            for (std::size_t start = 0; start <= text.size();) {
              const std::size_t comma = std::min(text.find(',', start), text.size());
              if (comma > start) values.push_back(text.substr(start, comma - start));
              start = comma + 1;
            }
            o.*member = std::move(values);
          },
          [member](const ServeOptions& o) {
            std::string joined;
            for (const std::string& v : o.*member) joined += (joined.empty() ? "" : ",") + v;
            return joined.empty() ? std::string("none") : joined;
          }};
}

std::vector<Setting> settings() {
  using O = ServeOptions;
  return {
      text("bind", &O::bind, "listening address; anything but loopback needs a token"),
      integer("port", &O::port, "TCP port; 0 picks a free one (logged as \"listening\")"),
      text("db", &O::db, "SQLite file of the graph, created when missing"),
      text("world", &O::world, "simulated world folder (map.yaml, map.pgm, objects.json)"),
      text("web_root", &O::web_root, "folder of the static dashboard served at /"),
      text("token", &O::token, "bearer token guarding mutating endpoints (prefer the variable)",
           true),
      text_list("allowed_hosts", &O::allowed_hosts,
                "host names besides localhost and this machine's addresses that requests may "
                "name in Host (comma-separated)"),
      text_list("allowed_origins", &O::allowed_origins,
                "origins besides the service's own whose pages may change it and open its "
                "WebSockets, e.g. https://app.foxglove.dev (comma-separated)"),
      integer("io_threads", &O::io_threads, "I/O threads"),
      integer("body_limit_bytes", &O::body_limit_bytes, "larger request bodies get 413"),
      real("read_timeout_s", &O::read_timeout_s, "seconds per request and keep-alive idle"),
      integer("ws_event_queue_limit", &O::ws_event_queue_limit,
              "unsent sequenced stream messages per client before close 4008"),
      integer("ws_message_max_bytes", &O::ws_message_max_bytes, "largest stream client message"),
      real("ws_idle_timeout_s", &O::ws_idle_timeout_s, "silent stream clients are closed, s"),
      integer("top_k", &O::top_k, "default k of POST /api/v1/viewpoints"),
      integer("max_k", &O::max_k, "largest k a viewpoint request may ask for"),
      real("novelty_eps", &O::novelty_eps, "paper eq. 2 threshold for POSTed nodes"),
      real("fov_range_m", &O::fov_range_m, "camera range of the best-guess FOVs, m"),
      real("cluster_eps", &O::cluster_eps, "DBSCAN eps on (x, y, cos t, sin t)"),
      integer("min_samples", &O::min_samples, "DBSCAN min_samples, the point included"),
      boolean("explore_on_empty", &O::explore_on_empty,
              "explore the world when the graph is empty"),
      real("explore_max_sim_time_s", &O::explore_max_sim_time_s,
           "robot-time cap of that exploration, s"),
      real("sim_rate", &O::sim_rate, "simulated robot seconds per wall second (1: real time)"),
      real("explore_sim_rate", &O::explore_sim_rate,
           "the same while the in-process simulated robot explores"),
      boolean("retire_stale_views", &O::retire_stale_views,
              "a mission's view without its object retires the stored views that showed it there"),
      integer("mission_queue_limit", &O::mission_queue_limit,
              "missions that may wait behind the running one; more get 409"),
      boolean("next_cluster_fallback", &O::next_cluster_fallback,
              "missions try the next-ranked VLPG cluster when local search fails"),
      boolean("search_unknown", &O::search_unknown,
              "missions for an object the graph does not know search where it has no views"),
      text("perception", &O::perception,
           "sim: the simulated encoder and detector; clip: CLIP on camera frames"),
      text("encoder", &O::perception, "older name of perception"),
      text("clip_weights", &O::clip_weights,
           "perception=clip: .safetensors with openai/CLIP's names; empty: the shipped model"),
      text("clip_vocab", &O::clip_vocab,
           "perception=clip: CLIP's BPE merges list; empty: the one shipped with the model"),
      integer("clip_threads", &O::clip_threads, "perception=clip: threads of one forward pass"),
      integer("clip_text_heads", &O::clip_text_heads,
              "perception=clip: text attention heads; 0 infers width / 64 as openai/CLIP does"),
      real("detection_rate_hz", &O::detection_rate_hz,
           "detections per robot second of a remote robot's frames at most; 0: detector's pace"),
      text("robot", &O::robot,
           "sim: the in-process simulated robot; remote: a robot connects at /api/v1/robot; "
           "ros2: a ROS 2 robot through foxglove_bridge at ros2_bridge"),
      real("robot_timeout_s", &O::robot_timeout_s,
           "a remote robot silent this long (pings included) is disconnected, s"),
      integer("robot_message_max_bytes", &O::robot_message_max_bytes,
              "largest robot-link message (maps, JPEG frames)"),
      text("ros2_bridge", &O::ros2_bridge, "robot=ros2: foxglove_bridge, ws://host:port"),
      text("ros2_odom_topic", &O::ros2_odom_topic, "robot=ros2: nav_msgs/Odometry"),
      text("ros2_tf_topic", &O::ros2_tf_topic, "robot=ros2: tf2_msgs/TFMessage"),
      text("ros2_tf_static_topic", &O::ros2_tf_static_topic, "robot=ros2: static transforms"),
      text("ros2_map_topic", &O::ros2_map_topic, "robot=ros2: nav_msgs/OccupancyGrid (latched)"),
      text("ros2_camera_topic", &O::ros2_camera_topic,
           "robot=ros2: sensor_msgs/CompressedImage or sensor_msgs/Image"),
      text("ros2_camera_info_topic", &O::ros2_camera_info_topic,
           "robot=ros2: sensor_msgs/CameraInfo; empty for none"),
      text("ros2_cmd_vel_topic", &O::ros2_cmd_vel_topic,
           "robot=ros2: geometry_msgs/Twist, or TwistStamped when advertised so"),
      text("ros2_goal_topic", &O::ros2_goal_topic, "robot=ros2: geometry_msgs/PoseStamped goals"),
      text("ros2_detections_topic", &O::ros2_detections_topic,
           "robot=ros2: std_msgs/String detections from the robot; empty: detect here"),
      text("ros2_map_frame", &O::ros2_map_frame, "robot=ros2: the map's frame"),
      text("ros2_odom_frame", &O::ros2_odom_frame, "robot=ros2: odometry's frame"),
      text("ros2_base_frame", &O::ros2_base_frame, "robot=ros2: the robot's frame"),
      text("ros2_control", &O::ros2_control,
           "robot=ros2: auto (goal_pose when the goal topic is advertised), cmd_vel, goal_pose"),
      real("ros2_odom_timeout_s", &O::ros2_odom_timeout_s,
           "robot=ros2: no odometry this long stops missions, s"),
      real("ros2_tf_timeout_s", &O::ros2_tf_timeout_s,
           "robot=ros2: a map -> odom transform this much older than odometry stops missions, s"),
  };
}

const Setting* find_setting(const std::vector<Setting>& table, const std::string& key) {
  for (const Setting& s : table) {
    if (s.key == key) return &s;
  }
  return nullptr;
}

void apply_config_file(ServeOptions& o, const std::vector<Setting>& table,
                       const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) fail("config " + file.string(), "cannot be read");
  const Json config = Json::parse(in, nullptr, false);
  if (config.is_discarded()) fail("config " + file.string(), "is not valid JSON");
  if (!config.is_object()) fail("config " + file.string(), "must hold a JSON object");
  for (const auto& [key, value] : config.items()) {
    const Setting* s = find_setting(table, key);
    if (!s) fail("config " + file.string(), "unknown key '" + key + "'");
    s->from_json(o, value, "config " + file.string() + ": " + key);
  }
}

// The flags as (key, value) pairs in order, and the config file they name, if any.
struct ParsedFlags {
  std::vector<std::pair<const Setting*, std::string>> values;
  std::string config;
};

ParsedFlags parse_flags(std::span<const std::string> args, const std::vector<Setting>& table) {
  ParsedFlags parsed;
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string flag = args[i];
    std::string value;
    bool has_value = false;
    if (const std::size_t eq = flag.find('='); eq != std::string::npos) {
      value = flag.substr(eq + 1);
      flag = flag.substr(0, eq);
      has_value = true;
    }
    const Setting* setting = nullptr;
    if (flag != "--config") {
      for (const Setting& s : table) {
        if (flag_of(s.key) == flag) setting = &s;
      }
      if (!setting) fail(flag, "unknown flag; see vlpg-nav serve --help");
    }
    if (!has_value) {
      if (i + 1 >= args.size()) fail(flag, "missing value");
      value = args[++i];
    }
    if (setting) {
      parsed.values.emplace_back(setting, value);
    } else {
      parsed.config = value;
    }
  }
  return parsed;
}

bool is_loopback(const std::string& bind) {
  boost::system::error_code ec;
  const boost::asio::ip::address address = boost::asio::ip::make_address(bind, ec);
  return !ec && address.is_loopback();
}

}  // namespace

void ServeOptions::validate() const {
  const auto reject = [](const std::string& key, const std::string& what) {
    throw ServeConfigError(key + ": " + what);
  };
  boost::system::error_code ec;
  boost::asio::ip::make_address(bind, ec);
  if (ec) reject("bind", "must be an IPv4 or IPv6 address, got '" + bind + "'");
  if (!is_loopback(bind) && token.empty()) {
    reject("bind", "binding " + bind +
                       " (not loopback) needs a token (VLPG_TOKEN or --token); refusing "
                       "to serve mutating endpoints unauthenticated");
  }
  const auto is_space = [](unsigned char c) { return std::isspace(c) != 0; };
  if (!token.empty() && std::all_of(token.begin(), token.end(), is_space)) {
    reject("token",
           "is only whitespace, which no Authorization header can carry; set a real "
           "token or none");
  }
  if (!token.empty() && (is_space(token.front()) || is_space(token.back()))) {
    reject("token", "starts or ends with whitespace, which HTTP strips from headers");
  }
  for (const std::string& host : allowed_hosts) {
    if (http::host_name(host).empty() || host.find(':') != std::string::npos) {
      reject("allowed_hosts", "'" + host + "' is not a host name (letters, digits, '-', '.')");
    }
  }
  for (const std::string& origin : allowed_origins) {
    if (!http::valid_origin(origin)) {
      reject("allowed_origins", "'" + origin + "' is not http(s)://host[:port]");
    }
  }
  if (port < 0 || port > 65535) reject("port", "must be in [0, 65535]");
  if (db.empty()) reject("db", "must not be empty");
  if (world.empty()) reject("world", "must not be empty");
  if (web_root.empty()) reject("web_root", "must not be empty");
  if (io_threads < 1 || io_threads > 256) reject("io_threads", "must be in [1, 256]");
  if (body_limit_bytes < 1) reject("body_limit_bytes", "must be >= 1");
  if (!(read_timeout_s > 0.0)) reject("read_timeout_s", "must be > 0");
  if (ws_event_queue_limit < 1) reject("ws_event_queue_limit", "must be >= 1");
  if (ws_message_max_bytes < 64) reject("ws_message_max_bytes", "must be >= 64");
  if (!(ws_idle_timeout_s > 0.0)) reject("ws_idle_timeout_s", "must be > 0");
  if (max_k < 1) reject("max_k", "must be >= 1");
  if (top_k < 1 || top_k > max_k) reject("top_k", "must be in [1, max_k]");
  if (!(novelty_eps > 0.0 && novelty_eps <= 1.0)) reject("novelty_eps", "must be in (0, 1]");
  if (!(fov_range_m > 0.0)) reject("fov_range_m", "must be > 0");
  if (!(cluster_eps > 0.0)) reject("cluster_eps", "must be > 0");
  if (min_samples < 1) reject("min_samples", "must be >= 1");
  if (!(explore_max_sim_time_s > 0.0)) reject("explore_max_sim_time_s", "must be > 0");
  if (!(sim_rate > 0.0 && sim_rate <= 1000.0)) reject("sim_rate", "must be in (0, 1000]");
  if (!(explore_sim_rate > 0.0 && explore_sim_rate <= 1000.0)) {
    reject("explore_sim_rate", "must be in (0, 1000]");
  }
  if (mission_queue_limit < 0) reject("mission_queue_limit", "must be >= 0");
  if (perception != "sim" && perception != "clip") {
    reject("perception", "must be sim or clip, got '" + perception + "'");
  }
  if (clip_threads < 1 || clip_threads > 64) reject("clip_threads", "must be in [1, 64]");
  if (clip_text_heads < 0 || clip_text_heads > 64) reject("clip_text_heads", "must be in [0, 64]");
  if (!(detection_rate_hz >= 0.0 && detection_rate_hz <= 1000.0)) {
    reject("detection_rate_hz", "must be in [0, 1000]");
  }
  if (robot != "sim" && robot != "remote" && robot != "ros2") {
    reject("robot", "must be sim, remote or ros2, got '" + robot + "'");
  }
  try {
    ros2_options(*this).validate();
  } catch (const std::invalid_argument& e) {
    // "Ros2Options.odom_topic must ..." names the serve key ros2_odom_topic.
    std::string what = e.what();
    if (what.rfind("Ros2Options.", 0) == 0) what = "ros2_" + what.substr(12);
    throw ServeConfigError(what);
  }
  if (!(robot_timeout_s > 0.0 && robot_timeout_s <= 3600.0)) {
    reject("robot_timeout_s", "must be in (0, 3600]");
  }
  if (robot_message_max_bytes < 1024) reject("robot_message_max_bytes", "must be >= 1024");
}

ServeOptions resolve_serve_options(std::span<const std::string> args,
                                   const std::map<std::string, std::string>& env) {
  const std::vector<Setting> table = settings();
  const ParsedFlags flags = parse_flags(args, table);
  ServeOptions o;
  std::string config = flags.config;
  if (config.empty()) {
    if (const auto it = env.find("VLPG_CONFIG"); it != env.end()) config = it->second;
  }
  if (!config.empty()) apply_config_file(o, table, config);
  for (const Setting& s : table) {
    if (const auto it = env.find(env_of(s.key)); it != env.end()) {
      s.from_text(o, it->second, env_of(s.key));
    }
  }
  for (const auto& [setting, value] : flags.values) {
    setting->from_text(o, value, flag_of(setting->key));
  }
  o.validate();
  return o;
}

std::map<std::string, std::string> vlpg_environment() {
  std::map<std::string, std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry = *e;
    const std::size_t eq = entry.find('=');
    if (eq != std::string::npos && entry.rfind("VLPG_", 0) == 0) {
      env[entry.substr(0, eq)] = entry.substr(eq + 1);
    }
  }
  return env;
}

std::string serve_usage() {
  std::ostringstream out;
  out << "Usage: vlpg-nav serve [--config FILE] [--KEY VALUE]...\n\n"
         "Precedence: built-in defaults < config file (--config FILE or VLPG_CONFIG; a JSON\n"
         "object of the keys below) < environment (VLPG_<KEY>) < flags (--key-with-dashes).\n\n";
  const ServeOptions defaults;
  for (const Setting& s : settings()) {
    out << "  " << flag_of(s.key) << " / " << env_of(s.key) << " (default " << s.show(defaults)
        << ")\n      " << s.key << ": " << s.help << "\n";
  }
  return out.str();
}

}  // namespace vlpg::server
