#pragma once
// The interface every controller offers to the robot's control loop and to the simulator: one
// noexcept step per cycle (50 Hz on Pepper). Set-up (maps, routes, patient profiles) happens in
// the concrete controller's configure(), which may allocate and throw; step() never does.
#include <vector>

#include "walkmate/control/step_io.hpp"
#include "walkmate/core/geometry.hpp"

namespace walkmate {

class Controller {
 public:
  virtual ~Controller() = default;
  Controller() = default;
  Controller(const Controller&) = delete;
  Controller& operator=(const Controller&) = delete;

  /// Short name used in benchmark rows ("non_assisted", "reactive", "blend", ...).
  virtual const char* name() const noexcept = 0;
  /// The therapist's walking course (map frame), or empty for none. Not real-time.
  virtual void set_route(const std::vector<Vec2>& route) { (void)route; }
  /// One control cycle: never throws, never blocks, allocates nothing of its own (the shared
  /// controller with blend.solver = slsqp: one malloc inside NLopt when asked). Any bad, stale or missing
  /// input yields a safe (decelerating) stop and a status that says why.
  virtual Status step(const StepInput& in, StepOutput& out) noexcept = 0;
};

}  // namespace walkmate
