#pragma once
// The path planner's budget clock (seconds from an arbitrary origin). On the robot it is the
// wall clock. A simulated run counts work instead, footprint checks at a nominal cost each, so
// that its plans, and the run, are the same however busy the machine is.
#include <chrono>
#include <cstdint>

namespace walkmate::planning_detail {

class PlanningClock {
 public:
  /// From now on the budget is counted in checks of seconds_per_check each (> 0).
  void count_work(double seconds_per_check) noexcept { seconds_per_check_ = seconds_per_check; }
  bool counts_work() const noexcept { return seconds_per_check_ > 0.0; }
  /// Where the footprint checks count themselves (stable for the clock's lifetime).
  std::uint64_t* check_counter() noexcept { return &checks_; }

  double now() const noexcept {
    if (counts_work()) return static_cast<double>(checks_) * seconds_per_check_;
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  }

 private:
  std::uint64_t checks_ = 0;
  double seconds_per_check_ = 0.0;
};

}  // namespace walkmate::planning_detail
