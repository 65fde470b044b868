#pragma once
// The person's intent from Pepper's joint signals (docs/method.md sections 1, 3, 5): per joint
//   tau_ext   = tau_total - tau_f - tau_m     (eq. 1; tau_total from the current, signed by the
//                                             deflection; tau_f a friction model; tau_m the
//                                             holding torque calibrated while nobody touches)
//   theta_err = theta_sensed - theta_commanded (eq. 2)
//   V_m       = (tau_ext, theta_err)           (eq. 3)
// Knee and hip pitch give forward/backward, hip roll east/west (rotation or lateral), the head
// joints an alternative input. The estimate is filtered against a 4-6 Hz tremor, detected with
// a threshold K (hysteresis, debounce, deadband), personalised online and supervised by the
// therapist's head-touch gestures (the lock; the reset of the bumper latch). It reads only joint
// signals and touch/bumper states, never forces. It reports what it sees of the bumpers, the
// legs' heat and the joints' validity; the safety layer decides (one guard per hazard).
#include <array>
#include <cstddef>
#include <memory>
#include <string>

#include "walkmate/core/geometry.hpp"
#include "walkmate/core/sensor_data.hpp"
#include "walkmate/core/status.hpp"
#include "walkmate/intent/intent_config.hpp"
#include "walkmate/intent/intent_events.hpp"
#include "walkmate/intent/patient_profile.hpp"
#include "walkmate/intent/personal_state.hpp"

namespace walkmate::intent {

/// What the estimator sees of the legs' heat (a report; the safety layer's thermal guard slows
/// and stops the robot).
enum class ThermalState : std::uint8_t {
  normal = 0,  ///< below the warning
  warning,     ///< warm or heating fast: less load asked for
  critical,    ///< Pepper's protection is active (status >= 2)
};
const char* to_string(ThermalState s) noexcept;

/// Eq. 3 for one joint, after calibration and filtering.
struct MotionVector {
  double tau_ext = 0.0;    ///< N m, joint coordinate (URDF sign)
  double theta_err = 0.0;  ///< rad, minus the calibrated no-touch deflection
};

inline constexpr std::size_t kMaxEventsPerUpdate = 4;
inline constexpr std::size_t kEventLogCapacity = 64;

struct IntentOutput {
  Status status = Status::not_configured;
  Twist2 u_h;                 ///< desired base twist (base frame), within the limits, zero when
                              ///< not pushing, locked or calibrating
  Vec2 pushed_velocity;       ///< the walk the push points to (base frame, m/s), as if east/west
                              ///< were translation; zero with u_h. u_h.linear() with east/west lateral
  double confidence = 0.0;    ///< 0..1: push strength over the threshold and joint agreement
  Vec2 push_force;            ///< estimated planar force at the contact, base frame (N)
  double push_magnitude = 0.0;///< |push_force| (N)
  double threshold = 0.0;     ///< the current push threshold K (N)
  bool pushing = false;
  bool locked = false;
  bool bumper_pressed = false;        ///< a bumper is pressed now (safety latches the stop)
  bool latch_reset_asked = false;     ///< the therapist's reset gesture ended in this update
  bool calibrating = false;
  bool ask_less_load = false; ///< the knee load is high: ask the person to lean less
  ThermalState thermal = ThermalState::normal;
  double knee_temperature = 0.0;  ///< deg C (the hottest leg joint's when warmer)
  std::array<MotionVector, kJointCount> motion{};  ///< V_m per joint
  std::size_t event_count = 0;    ///< events raised in this update (also kept in the log)
  std::array<IntentEvent, kMaxEventsPerUpdate> events{};
};

class IntentEstimator {
 public:
  IntentEstimator();
  ~IntentEstimator();
  IntentEstimator(IntentEstimator&&) noexcept;
  IntentEstimator& operator=(IntentEstimator&&) noexcept;

  /// Validates and applies the configuration and the patient's profile, resets all state
  /// (locked per supervision.start_locked, filters, adaptation from the profile) and starts a
  /// calibration of calibration_duration seconds. Throws InputError naming the key on bad input.
  /// May allocate.
  void configure(const IntentConfig& config, const PatientProfile& profile);
  bool configured() const noexcept;

  /// One cycle. now: seconds on the controller's clock (non-decreasing). Never allocates, never
  /// throws; invalid input gives a stop with a status naming it.
  IntentOutput update(double now, const JointSignals& joints, const ContactSensors& contacts) noexcept;

  // --- calibration of the no-touch holding torque tau_m (and deflection) ----------------------
  /// Averages the next `duration` seconds of updates (nobody may touch the robot); the output is
  /// a stop meanwhile. Fails (event, previous values kept) when the knee load varies too much.
  void start_calibration(double duration) noexcept;
  /// Sets a joint's holding torque (N m, joint coordinate) and no-touch deflection (rad) directly.
  void set_holding(JointId j, double tau_m, double theta_offset) noexcept;
  double holding_torque(JointId j) const noexcept;
  bool calibrated() const noexcept;

  // --- supervision ------------------------------------------------------------------------------
  /// For a therapist's console: the same effect as the lock gesture.
  void set_locked(bool locked) noexcept;

  // --- personalisation ------------------------------------------------------------------------
  PersonalState personal_state() const;
  /// Applies a learned state after checking it against the adaptation bounds; returns an empty
  /// string, or why it was refused (then nothing changes).
  std::string apply_personal_state(const PersonalState& s);
  /// load_personal_state() + apply_personal_state(); the message says what happened. A corrupt
  /// file is reported and ignored.
  std::string load_personal_state_file(const std::string& path);
  /// save_personal_state() of personal_state() under `person`; throws InputError on I/O failure.
  void save_personal_state_file(const std::string& path, const std::string& person) const;

  /// Events since the last pop, oldest first (the ring keeps the last kEventLogCapacity).
  bool pop_event(IntentEvent& out) noexcept;
  std::size_t dropped_events() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace walkmate::intent
