#ifndef VLPG_SERVER_SERVICE_EXPLORATION_RECORDER_H_
#define VLPG_SERVER_SERVICE_EXPLORATION_RECORDER_H_

#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string_view>

#include "db/exploration_store.h"
#include "server/http/stream_hub.h"
#include "server/service/mission_event_recorder.h"

namespace vlpg::server {

// Every exploration event is stored (COMMIT) and only then streamed on the "events" topic with
// its seq and "exploration_id", under the store's lock, as MissionEventRecorder does for
// missions: both share one seq, so the stream keeps one order over every activity.
class ExplorationRecorder {
 public:
  // Runs 'work' with the file's ExplorationStore, serialized with every other write of the file.
  using WithStore = std::function<void(const std::function<void(ExplorationStore&)>& work)>;

  ExplorationRecorder(WithStore with_store, std::shared_ptr<http::StreamHub> hub);

  // A new exploration of 'site' with 'bounds' (JSON) and its "accepted" event 'payload'.
  std::int64_t accept(SiteId site, const nlohmann::json& bounds, double stamp_s,
                      nlohmann::json payload);
  // Appends event 'type' of 'exploration' (the payload's "type") and 'transition'.
  std::int64_t record(std::int64_t exploration, std::string_view type, double stamp_s,
                      nlohmann::json payload,
                      const std::optional<MissionTransition>& transition = std::nullopt);
  // Stores 'progress' as the exploration's latest (not an event).
  void progress(std::int64_t exploration, const nlohmann::json& progress);
  void read(const std::function<void(ExplorationStore&)>& work) const { with_store_(work); }

 private:
  WithStore with_store_;
  std::shared_ptr<http::StreamHub> hub_;
};

}  // namespace vlpg::server

#endif  // VLPG_SERVER_SERVICE_EXPLORATION_RECORDER_H_
