#pragma once
// Lock-free single-producer single-consumer triple buffer: the writer never waits for the
// reader and the reader always gets the newest complete value. Three slots: the writer fills
// its back slot and swaps it with the middle one (marking it fresh); the reader swaps its front
// slot with the middle one when that is fresh. Neither side allocates; T is copied by value.
#include <atomic>
#include <cstdint>

namespace walkmate::planning_detail {

template <class T>
class TripleBuffer {
 public:
  /// Writer side (one thread).
  void write(const T& value) noexcept {
    slots_[back_] = value;
    back_ = static_cast<std::uint8_t>(middle_.exchange(static_cast<std::uint8_t>(back_ | kFresh), std::memory_order_acq_rel) & kIndex);
  }
  /// Reader side (one thread): copies the newest value; false while nothing was ever written.
  bool read(T& out) const noexcept {
    if ((middle_.load(std::memory_order_acquire) & kFresh) != 0) {
      front_ = static_cast<std::uint8_t>(middle_.exchange(front_, std::memory_order_acq_rel) & kIndex);
      has_value_ = true;
    }
    if (!has_value_) return false;
    out = slots_[front_];
    return true;
  }

 private:
  static constexpr std::uint8_t kIndex = 0x3, kFresh = 0x4;
  T slots_[3]{};
  std::uint8_t back_ = 0;                       // writer only
  mutable std::uint8_t front_ = 2;              // reader only
  mutable bool has_value_ = false;              // reader only
  mutable std::atomic<std::uint8_t> middle_{1}; // shared
  static_assert(std::atomic<std::uint8_t>::is_always_lock_free, "the hand-off must be lock-free");
};

}  // namespace walkmate::planning_detail
