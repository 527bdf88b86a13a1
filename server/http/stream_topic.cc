#include "server/http/stream_topic.h"

namespace vlpg::server::http {

const char* to_string(StreamTopic topic) {
  switch (topic) {
    case StreamTopic::kPose:
      return "pose";
    case StreamTopic::kMap:
      return "map";
    case StreamTopic::kFrame:
      return "frame";
    case StreamTopic::kEvents:
      return "events";
    case StreamTopic::kGraph:
      return "graph";
    case StreamTopic::kExploration:
      return "exploration";
  }
  return "?";
}

std::optional<StreamTopic> parse_stream_topic(std::string_view name) {
  for (std::size_t i = 0; i < kStreamTopicCount; ++i) {
    const auto topic = static_cast<StreamTopic>(i);
    if (name == to_string(topic)) return topic;
  }
  return std::nullopt;
}

bool is_latest_only(StreamTopic topic) {
  return topic == StreamTopic::kPose || topic == StreamTopic::kMap ||
         topic == StreamTopic::kFrame || topic == StreamTopic::kExploration;
}

}  // namespace vlpg::server::http
