#ifndef VLPG_SERVER_HTTP_STREAM_TOPIC_H_
#define VLPG_SERVER_HTTP_STREAM_TOPIC_H_

#include <cstddef>
#include <optional>
#include <string_view>

namespace vlpg::server::http {

// Topics of the dashboard stream. Latest-only topics keep at most the newest unsent message
// per client (a newer one replaces it and counts as dropped); sequenced topics queue every
// message, with the publisher's monotonically increasing 'seq'.
enum class StreamTopic {
  kPose,    // Latest-only: robot pose.
  kMap,     // Latest-only: occupancy / probability maps.
  kFrame,   // Latest-only: camera frames with the detection box.
  kEvents,  // Sequenced: mission and exploration events (seq from the store).
  kGraph,   // Sequenced: graph changes (seq = the graph's revision).
  // Latest-only: the running exploration's progress, frontiers, goal and path.
  kExploration,
};
inline constexpr std::size_t kStreamTopicCount = 6;

const char* to_string(StreamTopic topic);
std::optional<StreamTopic> parse_stream_topic(std::string_view name);
bool is_latest_only(StreamTopic topic);

}  // namespace vlpg::server::http

#endif  // VLPG_SERVER_HTTP_STREAM_TOPIC_H_
