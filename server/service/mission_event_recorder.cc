#include "server/service/mission_event_recorder.h"

#include <utility>

namespace vlpg::server {

MissionEventRecorder::MissionEventRecorder(WithStore with_store,
                                           std::shared_ptr<http::StreamHub> hub)
    : with_store_(std::move(with_store)), hub_(std::move(hub)) {}

std::int64_t MissionEventRecorder::accept(SiteId site, const std::string& text,
                                          const std::string& object, double stamp_s,
                                          nlohmann::json payload) {
  payload["type"] = to_string(MissionEventKind::kAccepted);
  const std::string stored = payload.dump();
  std::int64_t id = 0;
  with_store_([&](MissionStore& store) {
    id = store.create(site, text, object, stamp_s, stored);
    const std::int64_t seq = store.last_seq();
    payload["mission_id"] = id;
    hub_->publish(http::StreamTopic::kEvents, static_cast<std::uint64_t>(seq), payload);
  });
  return id;
}

std::int64_t MissionEventRecorder::record(std::int64_t mission, MissionEventKind kind,
                                          double stamp_s, nlohmann::json payload,
                                          const std::optional<MissionTransition>& transition) {
  payload["type"] = to_string(kind);
  const std::string stored = payload.dump();
  payload["mission_id"] = mission;
  if (const auto map = payload.find("probability_map"); map != payload.end()) {
    nlohmann::json data = std::move(*map);
    payload.erase("probability_map");
    data["mission_id"] = mission;
    hub_->publish(http::StreamTopic::kMap, data);
  }
  std::int64_t seq = 0;
  with_store_([&](MissionStore& store) {
    seq = transition ? store.append_event(mission, stamp_s, kind, stored, transition->state,
                                          transition->reason, transition->result)
                     : store.append_event(mission, stamp_s, kind, stored);
    hub_->publish(http::StreamTopic::kEvents, static_cast<std::uint64_t>(seq), payload);
  });
  return seq;
}

}  // namespace vlpg::server
