// The probe's recording and the process memory figures. This file also brings in the
// allocation counter (it replaces malloc for the whole test executable: exactly one source of
// an executable may include it).
#include "reliability/probe_controller.hpp"

#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <thread>
#include <cstdio>
#include <cstring>

#include "blending/malloc_counter.hpp"

namespace walkmate::reliability {

ProbeController::ProbeController(std::unique_ptr<Controller> inner, std::size_t reserve_steps)
    : inner_(std::move(inner)), shared_(dynamic_cast<const SharedController*>(inner_.get())) {
  records_.reserve(reserve_steps);
}

Status ProbeController::step(const StepInput& in, StepOutput& out) noexcept {
  Status s;
  if (in.now >= count_from_s_ && in.now < count_to_s_) {
    const test::MallocCounter counter;
    s = inner_->step(in, out);
    step_allocations_ += counter.count();
  } else {
    s = inner_->step(in, out);
  }
  ProbeRecord r;
  r.now = in.now;
  for (std::size_t i = 0; i < r.laser_stamp.size(); ++i) r.laser_stamp[i] = in.sensors.lasers[i].stamp;
  for (std::size_t i = 0; i < r.sonar_stamp.size(); ++i) r.sonar_stamp[i] = in.sensors.sonars[i].stamp;
  r.joints_stamp = in.joints.stamp;
  // The safety layer's frozen-sensor rule watches the legs (knee, hip pitch, hip roll).
  const auto& j = in.joints.value.joints;
  bool changed = records_.empty();
  for (std::size_t i = 0; i < 3; ++i) {
    changed = changed || j[i].sensed != last_sensed_[i] || j[i].current != last_current_[i];
    last_sensed_[i] = j[i].sensed;
    last_current_[i] = j[i].current;
  }
  r.joints_changed = changed;
  r.max_temperature_status = std::max(j[0].temperature_status, j[1].temperature_status);
  r.fallback = out.fallback;
  r.active_constraint = out.active_constraint;
  r.corridor_valid = out.corridor_valid;
  r.status = out.status;
  r.solver_evaluations = out.solver_evaluations;
  r.solver_slsqp_called = out.solver_slsqp_called;
  if (shared_ != nullptr) r.planner_status = shared_->details().planner_status;
  records_.push_back(r);
  if (planner_ready_at_ < 0.0 && r.planner_status != Status::perception_no_map &&
      r.planner_status != Status::not_configured) {
    planner_ready_at_ = in.now;
  }
  if (planner_ready_at_ < 0.0 && pace_dt_s_ > 0.0 && paced_s_ < pace_max_s_) {
    std::this_thread::sleep_for(std::chrono::duration<double>(pace_dt_s_));
    paced_s_ += pace_dt_s_;
  }
  if (speed_limit_ > 0.0) {
    const auto wall = std::chrono::steady_clock::now();
    if (!started_) {
      started_ = true;
      first_now_ = in.now;
      first_wall_ = wall;
    }
    const auto due = first_wall_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                       std::chrono::duration<double>((in.now - first_now_) / speed_limit_));
    if (due > wall) std::this_thread::sleep_until(due);
  }
  if (on_step_) on_step_(in.now);
  return s;
}

std::size_t heap_in_use_bytes() noexcept {
  const struct mallinfo2 m = mallinfo2();
  return m.uordblks + m.hblkhd;
}

std::size_t resident_bytes() noexcept {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (f == nullptr) return 0;
  unsigned long size = 0, resident = 0;
  const int n = std::fscanf(f, "%lu %lu", &size, &resident);
  std::fclose(f);
  return n == 2 ? resident * static_cast<std::size_t>(sysconf(_SC_PAGESIZE)) : 0;
}

std::size_t peak_resident_bytes() noexcept {
  std::FILE* f = std::fopen("/proc/self/status", "r");
  if (f == nullptr) return 0;
  char line[256];
  std::size_t kb = 0;
  while (std::fgets(line, sizeof line, f) != nullptr) {
    if (std::strncmp(line, "VmHWM:", 6) == 0) {
      unsigned long v = 0;
      if (std::sscanf(line + 6, "%lu", &v) == 1) kb = v;
    }
  }
  std::fclose(f);
  return kb * 1024;
}

}  // namespace walkmate::reliability
