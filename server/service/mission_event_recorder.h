#ifndef VLPG_SERVER_SERVICE_MISSION_EVENT_RECORDER_H_
#define VLPG_SERVER_SERVICE_MISSION_EVENT_RECORDER_H_

#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/nav/mission_types.h"
#include "db/mission_store.h"
#include "server/http/stream_hub.h"

namespace vlpg::server {

// Where an event moves its mission, in the event's transaction.
struct MissionTransition {
  MissionState state = MissionState::kExecuting;
  std::string reason;  // Why it ended other than in success.
  std::string result;  // JSON text of the outcome once it ended; empty: unchanged.
};

// Every mission event is stored (COMMIT) and only then streamed on the "events" topic with its
// seq, under the store's lock: the stream carries events in seq order and never one a client
// resyncing by seq could not read back. This is the one place that order is kept. Thread-safe
// as far as 'with_store' serializes.
class MissionEventRecorder {
 public:
  // Runs 'work' with the file's MissionStore, serialized with every other write of the file.
  using WithStore = std::function<void(const std::function<void(MissionStore&)>& work)>;

  MissionEventRecorder(WithStore with_store, std::shared_ptr<http::StreamHub> hub);

  // A new mission of 'site' with its kAccepted event 'payload'; returns its id.
  std::int64_t accept(SiteId site, const std::string& text, const std::string& object,
                      double stamp_s, nlohmann::json payload);
  // Appends event 'kind' of 'mission' with 'payload' (its "type" set to the kind's name) and
  // 'transition'; returns its seq. The stream gets the payload with the mission id; a
  // "probability_map" member is stored but streamed on the "map" topic only (it is large).
  std::int64_t record(std::int64_t mission, MissionEventKind kind, double stamp_s,
                      nlohmann::json payload,
                      const std::optional<MissionTransition>& transition = std::nullopt);
  // Runs 'work' (reads) with the store, serialized with the writes.
  void read(const std::function<void(MissionStore&)>& work) const { with_store_(work); }

 private:
  WithStore with_store_;
  std::shared_ptr<http::StreamHub> hub_;
};

}  // namespace vlpg::server

#endif  // VLPG_SERVER_SERVICE_MISSION_EVENT_RECORDER_H_
