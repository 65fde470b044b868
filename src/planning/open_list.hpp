#pragma once
// The open list of the grid searches (A* in grid_search.cpp, jump point search in
// jump_point_search.cpp): a binary min-heap of (f, cell) with lazy deletion. A cell may be
// pushed again with a better f; pop_open() skips the entries of cells already closed.
#include <algorithm>
#include <cstdint>
#include <functional>
#include <vector>

namespace walkmate::planning_detail {

/// Key: the f value's type (float keeps A*'s entries at 8 bytes: its heap is most of its time).
template <class Key>
class OpenList {
 public:
  explicit OpenList(std::size_t reserve) { heap_.reserve(reserve); }

  void push(double f, std::size_t cell) {
    heap_.push_back({static_cast<Key>(f), static_cast<std::uint32_t>(cell)});
    std::push_heap(heap_.begin(), heap_.end(), std::greater<>{});
  }
  /// The open cell of least f, marked closed in `stamp` (stamp[cell] = closed); false when the
  /// list holds no open cell any more.
  bool pop_open(std::vector<std::uint32_t>& stamp, std::uint32_t closed, std::size_t& cell) {
    while (!heap_.empty()) {
      std::pop_heap(heap_.begin(), heap_.end(), std::greater<>{});
      const std::size_t i = heap_.back().cell;
      heap_.pop_back();
      if (stamp[i] == closed) continue;  // stale entry
      stamp[i] = closed;
      cell = i;
      return true;
    }
    return false;
  }

 private:
  struct Entry {
    Key f;
    std::uint32_t cell;
    bool operator>(const Entry& o) const noexcept { return f > o.f; }
  };
  std::vector<Entry> heap_;
};

}  // namespace walkmate::planning_detail
