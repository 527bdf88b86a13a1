#include "core/perception/clip/text_embedding_cache.h"

namespace vlpg {

std::optional<std::vector<float>> TextEmbeddingCache::find(std::string_view text) {
  const std::lock_guard lock(mutex_);
  const auto it = index_.find(text);
  if (it == index_.end()) return std::nullopt;
  entries_.splice(entries_.begin(), entries_, it->second);  // Iterators stay valid.
  ++hits_;
  return it->second->second;
}

void TextEmbeddingCache::insert(std::string_view text, std::vector<float> embedding) {
  if (capacity_ == 0) return;
  const std::lock_guard lock(mutex_);
  if (const auto it = index_.find(text); it != index_.end()) {
    it->second->second = std::move(embedding);
    entries_.splice(entries_.begin(), entries_, it->second);
    return;
  }
  if (entries_.size() == capacity_) {
    index_.erase(entries_.back().first);
    entries_.pop_back();
  }
  entries_.emplace_front(std::string(text), std::move(embedding));
  index_.emplace(entries_.front().first, entries_.begin());
}

std::size_t TextEmbeddingCache::size() const {
  const std::lock_guard lock(mutex_);
  return entries_.size();
}

std::size_t TextEmbeddingCache::hits() const {
  const std::lock_guard lock(mutex_);
  return hits_;
}

}  // namespace vlpg
