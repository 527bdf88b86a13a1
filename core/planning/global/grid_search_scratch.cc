#include "core/planning/global/grid_search_scratch.h"

#include <algorithm>
#include <cassert>
#include <limits>

namespace vlpg {
namespace {

// Heap order: the top is the entry of lowest f, ties broken towards larger g (deeper nodes).
struct WorseEntry {
  template <typename Entry>
  bool operator()(const Entry& a, const Entry& b) const {
    return a.f > b.f || (a.f == b.f && a.g < b.g);
  }
};

}  // namespace

GridSearchScratch::GridSearchScratch(std::int32_t cell_count)
    : seen_(idx(cell_count), 0),
      closed_(idx(cell_count), 0),
      g_(idx(cell_count), 0.0),
      parent_(idx(cell_count), -1) {
  heap_.reserve(idx(cell_count));
}

void GridSearchScratch::begin_query() {
  heap_.clear();
  if (generation_ == std::numeric_limits<std::uint32_t>::max()) {
    std::fill(seen_.begin(), seen_.end(), 0u);
    std::fill(closed_.begin(), closed_.end(), 0u);
    generation_ = 0;
  }
  ++generation_;
}

void GridSearchScratch::open(std::int32_t i, double g, std::int32_t parent, double f) {
  seen_[idx(i)] = generation_;
  g_[idx(i)] = g;
  parent_[idx(i)] = parent;
  heap_.push_back({f, g, i});
  std::push_heap(heap_.begin(), heap_.end(), WorseEntry{});
}

std::int32_t GridSearchScratch::pop_best() {
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), WorseEntry{});
    const OpenEntry top = heap_.back();
    heap_.pop_back();
    // Entries superseded by a cheaper g for the same cell are stale.
    if (is_closed(top.index) || top.g > g_[idx(top.index)]) continue;
    closed_[idx(top.index)] = generation_;
    return top.index;
  }
  return -1;
}

std::vector<std::int32_t> GridSearchScratch::chain_to(std::int32_t goal) const {
  std::vector<std::int32_t> chain{goal};
  while (parent(chain.back()) != chain.back()) {
    assert(is_seen(chain.back()));
    chain.push_back(parent(chain.back()));
  }
  std::reverse(chain.begin(), chain.end());
  return chain;
}

}  // namespace vlpg
