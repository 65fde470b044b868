#pragma once
// A Controller decorator for the reliability tests: it forwards every cycle to the controller
// under test and records what the simulator's StepRecord does not carry: the stamps of the
// sources the safety layer times out (so a stop can be timed against the exact moment a timeout
// elapsed), whether the joint values changed (frozen sensors), the hottest leg joint's
// temperature status, the planner's status (shared controller), and the heap allocations made
// inside the wrapped step() during a chosen time window (heap_probe.cpp counts them).
#include <array>
#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <vector>

#include "walkmate/control/controller.hpp"
#include "walkmate/controller/shared_controller.hpp"

namespace walkmate::reliability {

struct ProbeRecord {
  double now = 0.0;
  std::array<double, kMaxLasers> laser_stamp{};
  std::array<double, 2> sonar_stamp{};
  double joints_stamp = 0.0;
  bool joints_changed = true;      ///< a watched joint's angle or current differs from last cycle
  int max_temperature_status = 0;  ///< hottest of knee and hip pitch (ALMemory status 0..3)
  Status planner_status = Status::not_configured;
  Status status = Status::not_configured;  ///< the step's (StepOutput::status)
  Fallback fallback = Fallback::none;  ///< the blend's fallback this cycle
  ActiveConstraint active_constraint = ActiveConstraint::none;
  bool corridor_valid = false;
  int solver_evaluations = 0;
  bool solver_slsqp_called = false;
};

class ProbeController final : public Controller {
 public:
  /// reserve_steps: records are reserved up front so the probe itself does not reallocate.
  ProbeController(std::unique_ptr<Controller> inner, std::size_t reserve_steps);

  const char* name() const noexcept override { return inner_->name(); }
  void set_route(const std::vector<Vec2>& route) override { inner_->set_route(route); }
  Status step(const StepInput& in, StepOutput& out) noexcept override;

  /// Counts heap allocations of the wrapped step() (this thread) while from_s <= now < to_s.
  void count_allocations(double from_s, double to_s) noexcept {
    count_from_s_ = from_s;
    count_to_s_ = to_s;
  }
  long step_allocations() const noexcept { return step_allocations_; }
  /// Real-time start: while the shared controller's planner has no map set up yet
  /// (perception_no_map), each step also waits dt of wall-clock time, as the robot's 50 Hz loop
  /// would; the simulation runs faster than real time and would otherwise outrun the planner's
  /// one-off map set-up on its worker thread. At most max_wait_s of waiting.
  void pace_until_planner_ready(double dt, double max_wait_s) noexcept {
    pace_dt_s_ = dt;
    pace_max_s_ = max_wait_s;
  }
  /// At most `times` times real time from the first step on (0: as fast as it goes): each step
  /// then waits until the wall clock has caught up with step time / times. The planner's worker
  /// answers in wall-clock time, so a simulation far faster than real time sees its corridors
  /// seconds of step time late (sixty times real time on a loaded CI machine: a heavy leaner's
  /// 30-minute session stood under an old corridor; the blend_late_corridor bench row measures
  /// that case). On the robot the corridor is at most a few cycles old.
  void limit_speed(double times) noexcept { speed_limit_ = times; }
  /// Simulated time at which the planner first reported something else (-1: never).
  double planner_ready_at() const noexcept { return planner_ready_at_; }
  /// Called after every step (outside the allocation count), e.g. to sample memory.
  void on_step(std::function<void(double now)> f) { on_step_ = std::move(f); }

  const std::vector<ProbeRecord>& records() const noexcept { return records_; }
  const SharedController* shared() const noexcept { return shared_; }

 private:
  std::unique_ptr<Controller> inner_;
  const SharedController* shared_ = nullptr;
  std::vector<ProbeRecord> records_;
  std::array<double, kJointCount> last_sensed_{}, last_current_{};
  double count_from_s_ = 1e300, count_to_s_ = 1e300;
  long step_allocations_ = 0;
  std::function<void(double)> on_step_;
  double pace_dt_s_ = 0.0, pace_max_s_ = 0.0, paced_s_ = 0.0;
  double planner_ready_at_ = -1.0;
  double speed_limit_ = 0.0, first_now_ = 0.0;
  std::chrono::steady_clock::time_point first_wall_;
  bool started_ = false;
};

/// Bytes the process holds on the heap right now (all malloc arenas plus mmapped blocks).
std::size_t heap_in_use_bytes() noexcept;
/// Resident set size of the process (bytes), from /proc/self/statm.
std::size_t resident_bytes() noexcept;
/// Peak resident set size (bytes), VmHWM from /proc/self/status.
std::size_t peak_resident_bytes() noexcept;

}  // namespace walkmate::reliability
