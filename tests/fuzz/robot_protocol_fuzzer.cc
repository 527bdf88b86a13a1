// Robot-link messages (server/robot/robot_protocol): every input is tried as a robot -> service
// frame (what the service reads from a robot) and as a service -> robot frame (what the
// standalone simulated robot reads from the service).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <variant>

#include "server/robot/robot_protocol.h"
#include "tests/fuzz/fuzz_util.h"

namespace {

namespace robot = vlpg::server::robot;
using nlohmann::json;

// The link answers a bad frame with {"op": "error", ...}: it must serialize and parse back.
void check_error_reply(const robot::RobotProtocolError& e) {
  const std::string reply = robot::to_json(robot::LinkError{e.code(), e.what(), e.field()}).dump();
  const robot::ServiceMessage parsed = robot::parse_service_message(reply);
  vlpg::fuzz::check(std::holds_alternative<robot::LinkError>(parsed),
                    "an error reply parses back as an error");
  vlpg::fuzz::check(std::get<robot::LinkError>(parsed).code == e.code(),
                    "an error reply keeps its code");
}

// A parsed message serializes (the service logs, stores and forwards them) and parses back.
template <typename Message, typename Parse>
void check_round_trip(const Message& message, Parse parse) {
  const std::string text = robot::to_json(message).dump();
  try {
    const auto again = parse(text);
    vlpg::fuzz::check(again.index() == message.index(), "a message parses back as its own op");
  } catch (const robot::RobotProtocolError& e) {
    std::fprintf(stderr, "re-parse of %s failed: %s (%s)\n", text.c_str(), e.what(),
                 e.field().c_str());
    vlpg::fuzz::check(false, "a parsed message serializes to a frame that parses");
  }
}

void check_robot_message(const robot::RobotMessage& message) {
  if (const auto* odometry = std::get_if<robot::Odometry>(&message)) {
    const vlpg::Pose2& p = odometry->state.pose;
    vlpg::fuzz::check(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta),
                      "odometry poses are finite");
  }
  if (const auto* frame = std::get_if<robot::Frame>(&message)) {
    vlpg::fuzz::check(frame->jpeg.size() >= 4, "a frame holds at least 4 bytes");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = vlpg::fuzz::as_text(data, size);
  try {
    const robot::RobotMessage message = robot::parse_robot_message(text);
    check_robot_message(message);
    check_round_trip(message, robot::parse_robot_message);
  } catch (const robot::RobotProtocolError& e) {
    check_error_reply(e);
  }
  try {
    const robot::ServiceMessage message = robot::parse_service_message(text);
    check_round_trip(message, robot::parse_service_message);
  } catch (const robot::RobotProtocolError& e) {
    check_error_reply(e);
  }
  return 0;
}
