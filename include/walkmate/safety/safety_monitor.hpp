#pragma once
// The last layer before the base (after Nav2's collision monitor). Per cycle:
//   assess(in)   checks the clock, every source's freshness and validity, frozen joint
//                sensors, the bumper latch and the thermal guard, and says whether the robot
//                must stop and by which factor speeds are reduced;
//   apply(...)   turns the controller's proposed command into the command sent to the base:
//                the stop command (decelerating within the limits) when assess() asked for a
//                stop or the stop distance rule fires, else the proposal held to the limits.
// A stale or missing source is detected on the first cycle its age exceeds the timeout, so the
// stop command starts at most one cycle after the timeout elapses (within two cycles).
// All calls are noexcept and allocation-free; configure() may allocate.
#include <array>
#include <string>

#include "walkmate/control/step_io.hpp"
#include "walkmate/safety/safety_config.hpp"

namespace walkmate {

struct SafetyVerdict {
  Status status = Status::ok;     ///< ok, limited, or the fault that stops the robot
  bool stop = false;              ///< the robot must be brought to a stop
  double dt_s = 0.02;             ///< the step time apply() uses: now - previous now, capped at max_dt_s
  double speed_factor = 1.0;      ///< thermal guard factor in [0, 1] for the speed limits
  double hottest_c = 0.0;         ///< the hottest guarded joint's temperature
  JointId hottest = JointId::knee_pitch;
};

class SafetyMonitor {
 public:
  /// check(config)'s message on error (and stays unconfigured).
  std::string configure(const SafetyConfig& config);
  bool configured() const noexcept { return configured_; }
  const SafetyConfig& config() const noexcept { return config_; }

  /// Forgets the clock, the sensor histories, the last command and every latch.
  void reset() noexcept;
  /// The therapist's reset of the bumper latch. Refused (false) while a bumper is still
  /// pressed in the latest contact data.
  bool reset_bumper_latch() noexcept;
  bool bumper_latched() const noexcept { return bumper_latched_; }
  bool thermal_stopped() const noexcept { return thermal_stopped_; }

  /// Checks one cycle's inputs (and advances the clock). The first fault by priority wins:
  /// not_configured, input_invalid_time, bumper_latched, stale/invalid odometry, laser, sonar,
  /// joints, touch, person, input_frozen_joints, thermal_stop; else limited or ok.
  Status assess(const StepInput& in, SafetyVerdict& verdict) noexcept;

  /// The command for the base. `clearance_m` and `obstacle_direction` (unit, base frame, (0,0)
  /// when unknown) feed the stop distance rule: closer than stop_distance_m, any motion toward
  /// the obstacle stops the robot (obstacle_too_close); moving away stays allowed. Otherwise
  /// the proposal is held to max_speed * factor and the acceleration limits from the last
  /// command. Returns the verdict's status, obstacle_too_close, or the proposal's fault.
  Status apply(const SafetyVerdict& verdict, const Twist2& proposed, double clearance_m, Vec2 obstacle_direction,
               Twist2& command) noexcept;

  /// The last command apply() produced (what the stop decelerates from).
  const Twist2& last_command() const noexcept { return last_command_; }
  /// The step time used by apply(): now - previous now, capped at max_dt_s.
  double dt() const noexcept { return dt_; }

 private:
  Status check_sources(const StepInput& in) noexcept;
  Status check_frozen(const StepInput& in) noexcept;
  Status check_thermal(const StepInput& in, SafetyVerdict& v) noexcept;

  SafetyConfig config_{};
  bool configured_ = false;
  bool have_time_ = false;
  double last_now_ = 0.0;
  double dt_ = 0.02;
  Twist2 last_command_{};
  bool bumper_latched_ = false;
  bool bumper_pressed_now_ = false;
  bool thermal_stopped_ = false;
  // Frozen-sensor history: the last joint stamp seen, and per joint the last values and since
  // when they have not changed.
  double joints_stamp_ = 0.0;
  bool have_joints_ = false;
  std::array<double, kJointCount> last_sensed_{}, last_current_{}, unchanged_since_{};
};

}  // namespace walkmate
