#pragma once
// The shared-control step the robot's controller calls at 50 Hz (issue 7): the person's push
// (or, in follow mode, the follow target) merged with the planner's corridor by the blend, with
// the compliance R_c(d) of the exact footprint clearance d as the hard weighting, behind the
// safety layer. One object composes the modules:
//
//   StepInput --> SafetyMonitor.assess (clock, freshness, validity, frozen joints, bumper latch,
//             |                          thermal guard)
//             +-> LocalClearanceMap      (prior map + live laser/sonar/bumper hits, exact d, n, g)
//             +-> IntentEstimator        (assisted / non-assisted: joint signals -> u_h)
//             |   or Follower            (follow: leg tracking -> u_h)
//             +-> CorridorPlanner        (worker thread; lock-free latest corridor -> u_c)
//             +-> Blender                (R_c(d) |u-u_h|^2 + (1-R_c(d)) |u-u_c|^2 + smoothing,
//             |                           hard limits and clearance constraints)
//             +-> SafetyMonitor.apply    (stop distance, decelerating stop) --> StepOutput
//
// The study's loops: assisted = a command only while the push exceeds the threshold K, the
// therapist has unlocked motion, and nothing blocks the way (the blend's constraints);
// non_assisted = the push, limited to the motion limits, nothing else; follow = the follow
// target through the same blend. configure() may allocate and throws InputError; step() is
// noexcept, allocation-free and never waits for the planner thread.
#include <memory>
#include <string>
#include <vector>

#include "walkmate/blending/blend_config.hpp"
#include "walkmate/clearance/footprint.hpp"
#include "walkmate/clearance/local_clearance_map.hpp"
#include "walkmate/control/controller.hpp"
#include "walkmate/control/planner_config.hpp"
#include "walkmate/core/sensor_layout.hpp"
#include "walkmate/follow/follower.hpp"
#include "walkmate/intent/intent_config.hpp"
#include "walkmate/intent/intent_estimator.hpp"
#include "walkmate/intent/patient_profile.hpp"
#include "walkmate/map/occupancy_grid.hpp"
#include "walkmate/planning/corridor.hpp"
#include "walkmate/planning/planning_config.hpp"
#include "walkmate/safety/safety_config.hpp"

namespace walkmate {

enum class ControlMode { assisted, non_assisted, follow };
const char* to_string(ControlMode m) noexcept;

/// The blend's defaults in the shared controller: lateral_correction_mps = 0.05 m/s.
BlendConfig shared_blend_defaults();

struct SharedControllerConfig {
  ControlMode mode = ControlMode::assisted;
  PlannerConfig planner;                 ///< compliance law, limits, control loop
  intent::IntentConfig intent;
  intent::PatientProfile patient;        ///< backward off and rotation by default
  SensorLayout layout = pepper_sensor_layout();
  FootprintConfig footprint;             ///< Pepper's shell
  LocalClearanceConfig clearance;        ///< the live window around the base
  /// Limits, compliance, stop distance, backward, reversed and lateral are taken from planner
  /// and patient. With east/west mapped to turning the robot may still slide 5 cm/s on its own
  /// to keep clear of a wall it passes (the person's sideways push never translates it).
  BlendConfig blend = shared_blend_defaults();
  SafetyConfig safety;
  bool use_planner = true;               ///< false: the corridor suggests "stand still"
  /// Simulation only: plan on the step's thread every inline_planning_period_s of step time
  /// instead of on the worker thread, so that a simulated run (faster than real time) is
  /// deterministic and sees the planner at a fixed rate. The planning time is left out of
  /// StepOutput::step_duration_s. Never on the robot: there the step must not block.
  bool inline_planning = false;
  double inline_planning_period_s = 0.2;
  PlanningConfig planning;
  FollowerConfig follower;
};

/// Empty when valid; else the first part's message.
std::string check(const SharedControllerConfig& c);

/// Why the last cycle's command is what it is, beyond StepOutput (for session summaries).
struct StepDetails {
  intent::IntentOutput intent;           ///< the estimator's full output (assisted modes)
  Status safety_status = Status::ok;
  Status blend_status = Status::ok;
  Status planner_status = Status::not_configured;
  double speed_factor = 1.0;
};

class SharedController final : public Controller {
 public:
  SharedController();
  ~SharedController() override;

  /// Validates everything and starts the planner thread. prior_map: the building's static map
  /// (unknown cells are not traversable); it may be null when only live sensing is wanted.
  /// Throws InputError (or std::invalid_argument from a part) naming the parameter and value.
  void configure(const SharedControllerConfig& config, std::shared_ptr<const OccupancyGrid> prior_map);
  const char* name() const noexcept override { return "blend"; }
  void set_route(const std::vector<Vec2>& route) override;
  Status step(const StepInput& in, StepOutput& out) noexcept override;

  // --- the therapist's controls (same effect as the head-touch gestures) ----------------------
  void set_locked(bool locked) noexcept;
  /// Resets the bumper latch of both the estimator and the safety layer; false while a bumper
  /// is still pressed.
  bool reset_bumper_latch() noexcept;
  /// Follow mode: follows this track id / the nearest person behind the robot.
  bool designate_person(int track_id, double now) noexcept;
  int designate_nearest_person_behind(const Pose2& map_T_base, double now) noexcept;

  const SharedControllerConfig& config() const noexcept;
  /// The estimator (calibration, personal state) of the assisted modes.
  intent::IntentEstimator& intent() noexcept;
  /// The newest corridor the step used (empty when none).
  const Corridor& corridor() const noexcept;
  const StepDetails& details() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace walkmate
