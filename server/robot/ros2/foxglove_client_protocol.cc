#include "server/robot/ros2/foxglove_client_protocol.h"

#include <algorithm>
#include <cstring>
#include <nlohmann/json.hpp>

namespace vlpg::server::robot::ros2 {
namespace {

using Json = nlohmann::json;

constexpr std::uint8_t kMessageDataOpcode = 0x01;
constexpr std::size_t kMessageDataHeaderBytes = 1 + 4 + 8;

std::vector<std::string> strings_of(const Json& j, const char* key) {
  std::vector<std::string> out;
  const auto it = j.find(key);
  if (it == j.end() || !it->is_array()) return out;
  for (const Json& v : *it) {
    if (v.is_string()) out.push_back(v.get<std::string>());
  }
  return out;
}

std::string string_of(const Json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : std::string();
}

bool read_channel(const Json& j, ServerChannel& c) {
  if (!j.is_object() || !j.contains("id") || !j["id"].is_number_unsigned()) return false;
  c.id = j["id"].get<std::uint32_t>();
  c.topic = string_of(j, "topic");
  c.encoding = string_of(j, "encoding");
  c.schema_name = string_of(j, "schemaName");
  c.schema_encoding = string_of(j, "schemaEncoding");
  return !c.topic.empty();
}

template <typename T>
T little_endian(const char* p) {
  T value;
  std::memcpy(&value, p, sizeof(T));  // The protocol's integers are little-endian, as is x86.
  return value;
}

}  // namespace

bool ServerInfo::has(std::string_view capability) const {
  return std::find(capabilities.begin(), capabilities.end(), capability) != capabilities.end();
}

ServerMessage parse_server_message(std::string_view text) {
  const Json j = Json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return ServerProtocolError{"not a JSON object"};
  const std::string op = string_of(j, "op");
  if (op.empty()) return ServerProtocolError{"no 'op'"};
  if (op == "serverInfo") {
    return ServerInfo{string_of(j, "name"), strings_of(j, "capabilities"),
                      strings_of(j, "supportedEncodings"), string_of(j, "sessionId")};
  }
  if (op == "advertise") {
    if (!j.contains("channels") || !j["channels"].is_array()) {
      return ServerProtocolError{"advertise without a 'channels' array"};
    }
    Advertise a;
    for (const Json& c : j["channels"]) {
      ServerChannel channel;
      if (read_channel(c, channel)) a.channels.push_back(std::move(channel));
    }
    return a;
  }
  if (op == "unadvertise") {
    Unadvertise u;
    if (j.contains("channelIds") && j["channelIds"].is_array()) {
      for (const Json& id : j["channelIds"]) {
        if (id.is_number_unsigned()) u.channel_ids.push_back(id.get<std::uint32_t>());
      }
    }
    return u;
  }
  if (op == "status") {
    const int level =
        j.contains("level") && j["level"].is_number_integer() ? j["level"].get<int>() : 0;
    return ServerStatus{level, string_of(j, "message")};
  }
  return Ignored{op};
}

bool parse_message_data(std::string_view frame, MessageData& out) {
  if (frame.size() < kMessageDataHeaderBytes ||
      static_cast<std::uint8_t>(frame[0]) != kMessageDataOpcode) {
    return false;
  }
  out.subscription_id = little_endian<std::uint32_t>(frame.data() + 1);
  out.timestamp_ns = little_endian<std::uint64_t>(frame.data() + 5);
  out.payload = frame.substr(kMessageDataHeaderBytes);
  return true;
}

std::string subscribe_message(std::uint32_t subscription_id, std::uint32_t channel_id) {
  return Json{
      {"op", "subscribe"},
      {"subscriptions", Json::array({{{"id", subscription_id}, {"channelId", channel_id}}})}}
      .dump();
}

std::string unsubscribe_message(std::uint32_t subscription_id) {
  return Json{{"op", "unsubscribe"}, {"subscriptionIds", Json::array({subscription_id})}}.dump();
}

std::string client_advertise_message(const ClientChannelSpec& channel) {
  return Json{{"op", "advertise"},
              {"channels", Json::array({{{"id", channel.id},
                                         {"topic", channel.topic},
                                         {"encoding", "cdr"},
                                         {"schemaName", channel.schema_name}}})}}
      .dump();
}

std::string client_unadvertise_message(std::uint32_t channel_id) {
  return Json{{"op", "unadvertise"}, {"channelIds", Json::array({channel_id})}}.dump();
}

std::string client_message_data(std::uint32_t channel_id, std::string_view payload) {
  std::string frame(1 + 4, '\0');
  frame[0] = static_cast<char>(kMessageDataOpcode);
  std::memcpy(frame.data() + 1, &channel_id, 4);
  frame.append(payload);
  return frame;
}

}  // namespace vlpg::server::robot::ros2
