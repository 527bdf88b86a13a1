#include "server/foxglove/foxglove_protocol.h"

#include <limits>

namespace vlpg::server::foxglove {
namespace {

using nlohmann::json;

// The unsigned 32-bit field 'key' of 'object', or an error naming 'where'.
bool read_id(const json& object, const char* key, const std::string& where, std::uint32_t& out,
             std::string& error) {
  const auto it = object.find(key);
  if (it == object.end() || !it->is_number_integer() || it->get<std::int64_t>() < 0 ||
      it->get<std::int64_t>() > std::numeric_limits<std::uint32_t>::max()) {
    error = where + "." + key + " must be an integer in [0, 2^32)";
    return false;
  }
  out = it->get<std::uint32_t>();
  return true;
}

bool read_string(const json& object, const char* key, const std::string& where, std::string& out,
                 std::string& error) {
  const auto it = object.find(key);
  if (it == object.end() || !it->is_string()) {
    error = where + "." + key + " must be a string";
    return false;
  }
  out = it->get<std::string>();
  return true;
}

// The array field 'key' of 'message', or nullptr with 'error' set.
const json* array_field(const json& message, const char* key, std::string& error) {
  const auto it = message.find(key);
  if (it == message.end() || !it->is_array()) {
    error = std::string(key) + " must be an array";
    return nullptr;
  }
  return &*it;
}

ClientMessage parse_subscribe(const json& message) {
  std::string error;
  const json* list = array_field(message, "subscriptions", error);
  if (!list) return ProtocolError{"subscribe: " + error};
  Subscribe out;
  for (std::size_t i = 0; i < list->size(); ++i) {
    const json& item = (*list)[i];
    const std::string where = "subscriptions[" + std::to_string(i) + "]";
    Subscription s;
    if (!item.is_object()) return ProtocolError{"subscribe: " + where + " must be an object"};
    if (!read_id(item, "id", where, s.id, error) ||
        !read_id(item, "channelId", where, s.channel_id, error)) {
      return ProtocolError{"subscribe: " + error};
    }
    out.subscriptions.push_back(s);
  }
  return out;
}

// The uint32 ids of array field 'key' (unsubscribe, client unadvertise).
bool parse_ids(const json& message, const char* key, std::vector<std::uint32_t>& ids,
               std::string& error) {
  const json* list = array_field(message, key, error);
  if (!list) return false;
  for (const json& id : *list) {
    if (!id.is_number_integer() || id.get<std::int64_t>() < 0 ||
        id.get<std::int64_t>() > std::numeric_limits<std::uint32_t>::max()) {
      error = std::string(key) + " must hold integers in [0, 2^32)";
      return false;
    }
    ids.push_back(id.get<std::uint32_t>());
  }
  return true;
}

ClientMessage parse_client_advertise(const json& message) {
  std::string error;
  const json* list = array_field(message, "channels", error);
  if (!list) return ProtocolError{"advertise: " + error};
  ClientAdvertise out;
  for (std::size_t i = 0; i < list->size(); ++i) {
    const json& item = (*list)[i];
    const std::string where = "channels[" + std::to_string(i) + "]";
    ClientChannel c;
    if (!item.is_object()) return ProtocolError{"advertise: " + where + " must be an object"};
    if (!read_id(item, "id", where, c.id, error) ||
        !read_string(item, "topic", where, c.topic, error) ||
        !read_string(item, "encoding", where, c.encoding, error) ||
        !read_string(item, "schemaName", where, c.schema_name, error)) {
      return ProtocolError{"advertise: " + error};
    }
    out.channels.push_back(std::move(c));
  }
  return out;
}

}  // namespace

ClientMessage parse_client_message(std::string_view text) {
  const json message = json::parse(text, nullptr, false);
  if (message.is_discarded()) return ProtocolError{"malformed JSON"};
  if (!message.is_object()) return ProtocolError{"a text message must be a JSON object"};
  const auto op = message.find("op");
  if (op == message.end() || !op->is_string()) {
    return ProtocolError{"a text message needs a string field \"op\""};
  }
  const std::string name = op->get<std::string>();
  std::string error;
  if (name == "subscribe") return parse_subscribe(message);
  if (name == "unsubscribe") {
    Unsubscribe out;
    if (!parse_ids(message, "subscriptionIds", out.subscription_ids, error)) {
      return ProtocolError{"unsubscribe: " + error};
    }
    return out;
  }
  if (name == "advertise") return parse_client_advertise(message);
  if (name == "unadvertise") {
    ClientUnadvertise out;
    if (!parse_ids(message, "channelIds", out.channel_ids, error)) {
      return ProtocolError{"unadvertise: " + error};
    }
    return out;
  }
  return ProtocolError{"unsupported op \"" + name + "\""};
}

std::variant<ClientMessageData, ProtocolError> parse_client_binary(std::string_view frame) {
  if (frame.empty() || static_cast<std::uint8_t>(frame[0]) != kMessageDataOpcode) {
    return ProtocolError{"unsupported binary opcode"};
  }
  if (frame.size() < 5) return ProtocolError{"binary message data shorter than 5 bytes"};
  std::uint32_t channel = 0;
  for (int i = 0; i < 4; ++i) {
    channel |= static_cast<std::uint32_t>(static_cast<std::uint8_t>(frame[1 + i])) << (8 * i);
  }
  return ClientMessageData{channel, frame.substr(5)};
}

std::string server_info(const std::string& name, const std::vector<std::string>& capabilities,
                        const std::vector<std::string>& supported_encodings,
                        const std::string& session_id) {
  return json{{"op", "serverInfo"},           {"name", name},
              {"capabilities", capabilities}, {"supportedEncodings", supported_encodings},
              {"metadata", json::object()},   {"sessionId", session_id}}
      .dump();
}

std::string status(StatusLevel level, const std::string& message) {
  return json{{"op", "status"}, {"level", static_cast<int>(level)}, {"message", message}}.dump();
}

std::string advertise(const json& channels) {
  return json{{"op", "advertise"}, {"channels", channels}}.dump();
}

std::string message_data_header(std::uint32_t subscription_id, std::uint64_t timestamp_ns) {
  std::string header(kMessageDataHeaderBytes, '\0');
  header[0] = static_cast<char>(kMessageDataOpcode);
  for (int i = 0; i < 4; ++i)
    header[1 + i] = static_cast<char>((subscription_id >> (8 * i)) & 0xff);
  for (int i = 0; i < 8; ++i) header[5 + i] = static_cast<char>((timestamp_ns >> (8 * i)) & 0xff);
  return header;
}

}  // namespace vlpg::server::foxglove
