// Foxglove WebSocket client messages (server/foxglove/foxglove_protocol): text frames (JSON) and
// binary frames (opcode, channel id, payload). Every input is tried as both.
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <variant>

#include "server/foxglove/foxglove_protocol.h"
#include "tests/fuzz/fuzz_util.h"

namespace {

namespace foxglove = vlpg::server::foxglove;

// The session answers a bad message with a status message: it must serialize and parse.
void check_status_reply(const foxglove::ProtocolError& error) {
  const nlohmann::json reply = nlohmann::json::parse(
      foxglove::status(foxglove::StatusLevel::kError, error.message), nullptr, false);
  vlpg::fuzz::check(reply.is_object() && reply.value("op", "") == "status",
                    "a protocol error becomes a status message");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view frame = vlpg::fuzz::as_text(data, size);
  const foxglove::ClientMessage message = foxglove::parse_client_message(frame);
  if (const auto* error = std::get_if<foxglove::ProtocolError>(&message)) {
    check_status_reply(*error);
  }
  const auto binary = foxglove::parse_client_binary(frame);
  if (const auto* error = std::get_if<foxglove::ProtocolError>(&binary)) {
    check_status_reply(*error);
  } else {
    const auto& parsed = std::get<foxglove::ClientMessageData>(binary);
    vlpg::fuzz::check(size >= 5 && data[0] == foxglove::kMessageDataOpcode,
                      "message data has the opcode and a channel id");
    vlpg::fuzz::check(
        parsed.payload.data() == frame.data() + 5 && parsed.payload.size() == size - 5,
        "the payload is the frame after its 5-byte header");
  }
  return 0;
}
