#ifndef VLPG_SERVER_FOXGLOVE_FOXGLOVE_PROTOCOL_H_
#define VLPG_SERVER_FOXGLOVE_FOXGLOVE_PROTOCOL_H_

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

// The Foxglove WebSocket protocol v1 (foxglove/ws-protocol docs/spec.md): the messages this
// server sends and the client messages it understands, without sockets.
namespace vlpg::server::foxglove {

inline constexpr const char* kSubprotocol = "foxglove.websocket.v1";
inline constexpr std::uint8_t kMessageDataOpcode = 0x01;  // Server and client binary opcode.
inline constexpr std::size_t kMessageDataHeaderBytes = 1 + 4 + 8;

enum class StatusLevel { kInfo = 0, kWarning = 1, kError = 2 };

struct Subscription {
  std::uint32_t id = 0;          // Chosen by the client.
  std::uint32_t channel_id = 0;  // One of the advertised channels.
};
struct Subscribe {
  std::vector<Subscription> subscriptions;
};
struct Unsubscribe {
  std::vector<std::uint32_t> subscription_ids;
};
struct ClientChannel {
  std::uint32_t id = 0;
  std::string topic;
  std::string encoding;
  std::string schema_name;
};
struct ClientAdvertise {
  std::vector<ClientChannel> channels;
};
struct ClientUnadvertise {
  std::vector<std::uint32_t> channel_ids;
};
// A client text message that is not valid JSON, not an object, lacks or misuses a field, or
// names an operation this server does not offer; 'message' says which.
struct ProtocolError {
  std::string message;
};

using ClientMessage =
    std::variant<Subscribe, Unsubscribe, ClientAdvertise, ClientUnadvertise, ProtocolError>;

// Parses one client text frame.
ClientMessage parse_client_message(std::string_view text);

// A client binary frame of opcode 1: the client channel and the payload.
struct ClientMessageData {
  std::uint32_t channel_id = 0;
  std::string_view payload;  // Into the parsed frame.
};
// Parses one client binary frame; ProtocolError for another opcode or a short frame.
std::variant<ClientMessageData, ProtocolError> parse_client_binary(std::string_view frame);

// {"op":"serverInfo",...}.
std::string server_info(const std::string& name, const std::vector<std::string>& capabilities,
                        const std::vector<std::string>& supported_encodings,
                        const std::string& session_id);
// {"op":"status","level":...,"message":...}.
std::string status(StatusLevel level, const std::string& message);
// {"op":"advertise","channels":[...]}: 'channels' holds the channel objects.
std::string advertise(const nlohmann::json& channels);

// The 13-byte header of a server Message Data frame: opcode 1, the little-endian uint32
// 'subscription_id' and uint64 'timestamp_ns'; the payload follows it.
std::string message_data_header(std::uint32_t subscription_id, std::uint64_t timestamp_ns);

}  // namespace vlpg::server::foxglove

#endif  // VLPG_SERVER_FOXGLOVE_FOXGLOVE_PROTOCOL_H_
