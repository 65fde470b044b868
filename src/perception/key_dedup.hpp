#pragma once
// A set of OctoMap keys for one scan's updates: open addressing with a generation counter, so
// that clearing it between scans costs nothing and a scan's cell updates are applied once per
// cell (as insertPointCloud does), without the per-element allocation of octomap::KeySet.
#include <octomap/OcTreeKey.h>

#include <cstdint>
#include <vector>

namespace walkmate::perception_detail {

class KeyDedup {
 public:
  explicit KeyDedup(std::size_t capacity_pow2 = 1u << 14) { resize(capacity_pow2); }

  /// Forgets every key (O(1)).
  void clear() {
    keys_.clear();
    if (++generation_ == 0) {  // wrapped: stale slots could look current, so wipe them
      for (Slot& s : slots_) s.gen = 0u;
      generation_ = 1;
    }
  }
  /// Inserts k; false when it was already there.
  bool insert(const octomap::OcTreeKey& k) {
    if (2 * (keys_.size() + 1) > slots_.size()) grow();
    return insert_slot(k);
  }
  bool contains(const octomap::OcTreeKey& k) const {
    std::size_t i = hash(k) & mask_;
    while (slots_[i].gen == generation_) {
      if (slots_[i].key == k) return true;
      i = (i + 1) & mask_;
    }
    return false;
  }
  /// The keys in insertion order.
  const std::vector<octomap::OcTreeKey>& keys() const { return keys_; }

 private:
  static std::size_t hash(const octomap::OcTreeKey& k) {
    const std::uint64_t h = static_cast<std::uint64_t>(k[0]) * 73856093u ^
                            static_cast<std::uint64_t>(k[1]) * 19349663u ^
                            static_cast<std::uint64_t>(k[2]) * 83492791u;
    return static_cast<std::size_t>(h ^ (h >> 17));
  }
  bool insert_slot(const octomap::OcTreeKey& k) {
    std::size_t i = hash(k) & mask_;
    while (slots_[i].gen == generation_) {
      if (slots_[i].key == k) return false;
      i = (i + 1) & mask_;
    }
    slots_[i].gen = generation_;
    slots_[i].key = k;
    keys_.push_back(k);
    return true;
  }
  void resize(std::size_t n) {
    slots_.assign(n, Slot{});
    mask_ = n - 1;
    generation_ = 1;
  }
  void grow() {
    const std::vector<octomap::OcTreeKey> old = keys_;
    resize(slots_.size() * 2);
    keys_.clear();
    for (const auto& k : old) insert_slot(k);
  }

  // Generation and key side by side: one cache line per probe.
  struct Slot {
    std::uint32_t gen = 0;
    octomap::OcTreeKey key;
  };
  std::vector<Slot> slots_;
  std::vector<octomap::OcTreeKey> keys_;
  std::size_t mask_ = 0;
  std::uint32_t generation_ = 1;
};

}  // namespace walkmate::perception_detail
