#include "server/http/stream_hub.h"

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "server/http/websocket_session.h"

namespace vlpg::server::http {

void StreamHubOptions::validate() const {
  if (event_queue_limit < 1) {
    throw std::invalid_argument("StreamHubOptions.event_queue_limit must be >= 1");
  }
}

StreamHub::StreamHub(StreamHubOptions options) : options_(options) { options_.validate(); }

void StreamHub::publish(StreamTopic topic, const nlohmann::json& data) {
  if (!is_latest_only(topic)) {
    throw std::invalid_argument(std::string("StreamHub::publish: topic '") + to_string(topic) +
                                "' is sequenced; pass a seq");
  }
  notify_observers(topic, std::nullopt, data);
  const nlohmann::json envelope = {{"topic", to_string(topic)}, {"data", data}};
  broadcast(topic, std::make_shared<const std::string>(envelope.dump()));
}

void StreamHub::publish(StreamTopic topic, std::uint64_t seq, const nlohmann::json& data) {
  if (is_latest_only(topic)) {
    throw std::invalid_argument(std::string("StreamHub::publish: topic '") + to_string(topic) +
                                "' is latest-only; it takes no seq");
  }
  notify_observers(topic, seq, data);
  const nlohmann::json envelope = {{"topic", to_string(topic)}, {"seq", seq}, {"data", data}};
  broadcast(topic, std::make_shared<const std::string>(envelope.dump()));
}

void StreamHub::broadcast(StreamTopic topic, std::shared_ptr<const std::string> message) {
  std::vector<std::weak_ptr<WebsocketSession>> snapshot;
  {
    const std::lock_guard lock(mutex_);
    snapshot.reserve(sessions_.size());
    for (const auto& [raw, weak] : sessions_) snapshot.push_back(weak);
  }
  for (const auto& weak : snapshot) {
    if (const auto session = weak.lock(); session && session->subscribed(topic)) {
      session->send(topic, message);
      published_.fetch_add(1);
    }
  }
}

void StreamHub::add_observer(const std::shared_ptr<StreamObserver>& observer) {
  const std::lock_guard lock(mutex_);
  observers_.push_back(observer);
}

std::vector<std::shared_ptr<StreamObserver>> StreamHub::live_observers() const {
  std::vector<std::shared_ptr<StreamObserver>> live;
  const std::lock_guard lock(mutex_);
  for (const auto& weak : observers_) {
    if (auto observer = weak.lock()) live.push_back(std::move(observer));
  }
  return live;
}

void StreamHub::notify_observers(StreamTopic topic, std::optional<std::uint64_t> seq,
                                 const nlohmann::json& data) {
  for (const auto& observer : live_observers()) observer->on_publish(topic, seq, data);
}

void StreamHub::close_all() {
  for (const auto& observer : live_observers()) observer->close_all();
  std::vector<std::weak_ptr<WebsocketSession>> snapshot;
  {
    const std::lock_guard lock(mutex_);
    for (const auto& [raw, weak] : sessions_) snapshot.push_back(weak);
  }
  for (const auto& weak : snapshot) {
    if (const auto session = weak.lock()) session->close_going_away();
  }
}

std::size_t StreamHub::clients() const {
  std::size_t observed = 0;
  for (const auto& observer : live_observers()) observed += observer->clients();
  const std::lock_guard lock(mutex_);
  return sessions_.size() + observed;
}

std::uint64_t StreamHub::dropped(StreamTopic topic) const {
  return dropped_[static_cast<std::size_t>(topic)].load();
}

std::uint64_t StreamHub::dropped_total() const {
  std::uint64_t total = 0;
  for (const auto& d : dropped_) total += d.load();
  return total;
}

void StreamHub::join(const std::shared_ptr<WebsocketSession>& session) {
  const std::lock_guard lock(mutex_);
  sessions_[session.get()] = session;
}

void StreamHub::leave(WebsocketSession* session) {
  const std::lock_guard lock(mutex_);
  sessions_.erase(session);
}

void StreamHub::count_dropped(StreamTopic topic) {
  dropped_[static_cast<std::size_t>(topic)].fetch_add(1);
}

}  // namespace vlpg::server::http
