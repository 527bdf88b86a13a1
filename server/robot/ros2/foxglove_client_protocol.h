#ifndef VLPG_SERVER_ROBOT_ROS2_FOXGLOVE_CLIENT_PROTOCOL_H_
#define VLPG_SERVER_ROBOT_ROS2_FOXGLOVE_CLIENT_PROTOCOL_H_

#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

// The client side of the Foxglove WebSocket protocol v1 (foxglove/ws-protocol docs/spec.md) as
// foxglove_bridge speaks it: the server messages a client reads and the messages it sends,
// without sockets. Server messages this client has no use for parse to Ignored.
namespace vlpg::server::robot::ros2 {

struct ServerInfo {
  std::string name;
  std::vector<std::string> capabilities;  // "clientPublish", "services", ...
  std::vector<std::string> supported_encodings;
  std::string session_id;
  bool has(std::string_view capability) const;
};
struct ServerChannel {  // One advertised topic.
  std::uint32_t id = 0;
  std::string topic;
  std::string encoding;     // "cdr" for ROS 2.
  std::string schema_name;  // "nav_msgs/msg/Odometry".
  std::string schema_encoding;
};
struct Advertise {
  std::vector<ServerChannel> channels;
};
struct Unadvertise {
  std::vector<std::uint32_t> channel_ids;
};
struct ServerStatus {
  int level = 0;  // 0 info, 1 warning, 2 error.
  std::string message;
};
struct Ignored {
  std::string op;
};
// A server text message that is not JSON, lacks a field or misuses one; 'message' says which.
struct ServerProtocolError {
  std::string message;
};
using ServerMessage =
    std::variant<ServerInfo, Advertise, Unadvertise, ServerStatus, Ignored, ServerProtocolError>;

// Parses one server text frame. A malformed channel in an advertise is left out (the rest
// stand), as Foxglove's own client does.
ServerMessage parse_server_message(std::string_view text);

// A server binary frame of opcode 1.
struct MessageData {
  std::uint32_t subscription_id = 0;
  std::uint64_t timestamp_ns = 0;
  std::string_view payload;  // Into the parsed frame.
};
// Parses a server Message Data frame (opcode 1) into 'out'; false for the other opcodes (time,
// service call responses) and for frames shorter than the header.
bool parse_message_data(std::string_view frame, MessageData& out);

struct ClientChannelSpec {
  std::uint32_t id = 0;
  std::string topic;
  std::string schema_name;
};

std::string subscribe_message(std::uint32_t subscription_id, std::uint32_t channel_id);
std::string unsubscribe_message(std::uint32_t subscription_id);
// Client advertise of 'channel' with encoding cdr (foxglove_bridge resolves the schema itself).
std::string client_advertise_message(const ClientChannelSpec& channel);
std::string client_unadvertise_message(std::uint32_t channel_id);
// The binary Client Message Data frame: opcode 1, the little-endian uint32 channel id, payload.
std::string client_message_data(std::uint32_t channel_id, std::string_view payload);

}  // namespace vlpg::server::robot::ros2

#endif  // VLPG_SERVER_ROBOT_ROS2_FOXGLOVE_CLIENT_PROTOCOL_H_
