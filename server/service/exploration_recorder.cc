#include "server/service/exploration_recorder.h"

#include <string>
#include <utility>

namespace vlpg::server {

ExplorationRecorder::ExplorationRecorder(WithStore with_store, std::shared_ptr<http::StreamHub> hub)
    : with_store_(std::move(with_store)), hub_(std::move(hub)) {}

std::int64_t ExplorationRecorder::accept(SiteId site, const nlohmann::json& bounds, double stamp_s,
                                         nlohmann::json payload) {
  payload["type"] = to_string(MissionState::kAccepted);
  const std::string stored = payload.dump();
  std::int64_t id = 0;
  with_store_([&](ExplorationStore& store) {
    id = store.create(site, bounds.dump(), stamp_s, stored);
    payload["exploration_id"] = id;
    hub_->publish(http::StreamTopic::kEvents, static_cast<std::uint64_t>(store.last_seq()),
                  payload);
  });
  return id;
}

std::int64_t ExplorationRecorder::record(std::int64_t exploration, std::string_view type,
                                         double stamp_s, nlohmann::json payload,
                                         const std::optional<MissionTransition>& transition) {
  payload["type"] = type;
  const std::string stored = payload.dump();
  payload["exploration_id"] = exploration;
  std::int64_t seq = 0;
  with_store_([&](ExplorationStore& store) {
    seq = transition ? store.append_event(exploration, stamp_s, type, stored, transition->state,
                                          transition->reason, transition->result)
                     : store.append_event(exploration, stamp_s, type, stored);
    hub_->publish(http::StreamTopic::kEvents, static_cast<std::uint64_t>(seq), payload);
  });
  return seq;
}

void ExplorationRecorder::progress(std::int64_t exploration, const nlohmann::json& progress) {
  const std::string text = progress.dump();
  with_store_([&](ExplorationStore& store) { store.set_progress(exploration, text); });
}

}  // namespace vlpg::server
