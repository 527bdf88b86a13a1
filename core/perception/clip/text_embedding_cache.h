#ifndef VLPG_CORE_PERCEPTION_CLIP_TEXT_EMBEDDING_CACHE_H_
#define VLPG_CORE_PERCEPTION_CLIP_TEXT_EMBEDDING_CACHE_H_

#include <cstddef>
#include <list>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

namespace vlpg {

// The embeddings of the last 'capacity' distinct prompts, least recently used evicted first: a
// query's prompt and "A photo of something else" are embedded once per process, not per query.
// Thread-safe; capacity 0 keeps nothing.
class TextEmbeddingCache {
 public:
  explicit TextEmbeddingCache(std::size_t capacity) : capacity_(capacity) {}

  // The embedding stored for 'text', marked as just used; nullopt if none.
  std::optional<std::vector<float>> find(std::string_view text);
  // Stores 'embedding' for 'text', evicting the least recently used entry when full.
  void insert(std::string_view text, std::vector<float> embedding);

  std::size_t size() const;
  std::size_t hits() const;

 private:
  using Entry = std::pair<std::string, std::vector<float>>;

  const std::size_t capacity_;
  mutable std::mutex mutex_;
  std::list<Entry> entries_;  // Most recently used first.
  std::unordered_map<std::string_view, std::list<Entry>::iterator> index_;  // Keys in entries_.
  std::size_t hits_ = 0;
};

}  // namespace vlpg

#endif  // VLPG_CORE_PERCEPTION_CLIP_TEXT_EMBEDDING_CACHE_H_
