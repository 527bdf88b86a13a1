#include "server/http/ws_outbox.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

namespace vlpg::server::http {

WsFrame text_frame(std::shared_ptr<const std::string> body) {
  WsFrame frame;
  frame.body = std::move(body);
  return frame;
}

WsFrame text_frame(std::string body) {
  return text_frame(std::make_shared<const std::string>(std::move(body)));
}

WsOutbox::WsOutbox(std::size_t queue_limit, std::size_t slot_count)
    : queue_limit_(queue_limit), slots_(slot_count) {
  if (queue_limit_ < 1) throw std::invalid_argument("WsOutbox queue_limit must be >= 1");
}

bool WsOutbox::push(WsFrame frame) {
  if (queued_ >= queue_limit_) return false;
  entries_.push_back({false, 0, std::move(frame)});
  ++queued_;
  return true;
}

bool WsOutbox::put_latest(std::size_t slot, WsFrame frame) {
  if (slot >= slots_.size()) {
    throw std::out_of_range("WsOutbox: no latest-only slot " + std::to_string(slot));
  }
  std::optional<WsFrame>& held = slots_[slot];
  const bool replaced = held.has_value();
  if (!replaced) entries_.push_back({true, slot, {}});
  held = std::move(frame);
  return replaced;
}

std::optional<WsFrame> WsOutbox::pop() {
  while (!entries_.empty()) {
    Entry next = std::move(entries_.front());
    entries_.pop_front();
    if (!next.marker) {
      --queued_;
      return std::move(next.frame);
    }
    std::optional<WsFrame>& held = slots_[next.slot];
    if (!held) continue;  // Cannot happen while discard() removes markers; kept as a guard.
    std::optional<WsFrame> frame = std::move(held);
    held.reset();
    return frame;
  }
  return std::nullopt;
}

void WsOutbox::discard(std::size_t key) {
  const auto before = entries_.size();
  std::erase_if(entries_,
                [key](const Entry& e) { return e.marker ? e.slot == key : e.frame.key == key; });
  if (key < slots_.size()) slots_[key].reset();
  // Markers were removed too; recount the FIFO frames.
  if (entries_.size() != before) {
    queued_ = static_cast<std::size_t>(
        std::count_if(entries_.begin(), entries_.end(), [](const Entry& e) { return !e.marker; }));
  }
}

void WsOutbox::clear() {
  entries_.clear();
  for (auto& slot : slots_) slot.reset();
  queued_ = 0;
}

}  // namespace vlpg::server::http
