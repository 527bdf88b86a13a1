#ifndef VLPG_CORE_PLANNING_GLOBAL_GRID_SEARCH_SCRATCH_H_
#define VLPG_CORE_PLANNING_GLOBAL_GRID_SEARCH_SCRATCH_H_

#include <cstdint>
#include <vector>

namespace vlpg {

// Per-cell search state (g-score, parent, open/closed) and the open heap, sized once to a grid
// and reused across queries: a generation stamp marks which entries belong to the current query,
// so starting a query costs O(1) and repeated queries allocate nothing.
class GridSearchScratch {
 public:
  explicit GridSearchScratch(std::int32_t cell_count);

  // Forgets the previous query.
  void begin_query();

  bool is_seen(std::int32_t i) const { return seen_[idx(i)] == generation_; }
  bool is_closed(std::int32_t i) const { return closed_[idx(i)] == generation_; }
  double g(std::int32_t i) const { return g_[idx(i)]; }  // Valid when is_seen(i).
  std::int32_t parent(std::int32_t i) const { return parent_[idx(i)]; }

  // Records 'g' and 'parent' for cell 'i' and pushes it on the open heap with priority 'f'.
  void open(std::int32_t i, double g, std::int32_t parent, double f);
  // Pops the open entry of lowest f (ties: larger g) that is neither closed nor stale, closes it
  // and returns it; returns -1 when the open heap is empty.
  std::int32_t pop_best();

  // Cells from the query's start (whose parent is itself) to 'goal', following parents.
  std::vector<std::int32_t> chain_to(std::int32_t goal) const;

 private:
  struct OpenEntry {
    double f;
    double g;
    std::int32_t index;
  };
  static std::size_t idx(std::int32_t i) { return static_cast<std::size_t>(i); }

  std::uint32_t generation_ = 0;
  std::vector<std::uint32_t> seen_;
  std::vector<std::uint32_t> closed_;
  std::vector<double> g_;
  std::vector<std::int32_t> parent_;
  std::vector<OpenEntry> heap_;
};

}  // namespace vlpg

#endif  // VLPG_CORE_PLANNING_GLOBAL_GRID_SEARCH_SCRATCH_H_
