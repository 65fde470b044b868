#pragma once
// The shared-control step the robot's controller calls at 50 Hz (issue 7): the person's push
// (or, in follow mode, the follow target) merged with the planner's corridor by the blend, with
// the compliance R_c(d) of the exact footprint clearance d as the hard weighting, behind the
// safety layer. One object composes the modules:
//
//   StepInput --> 1 SafetyMonitor.assess  (clock, freshness, validity, frozen joints, bumper latch,
//             |                           thermal guard)
//             +-> 2 LocalClearanceMap     (prior map + live laser/sonar/bumper hits: d, n)
//             +-> 3 the intent source     (pushed modes: IntentEstimator, joints -> u_h;
//             |                            follow: Follower, leg tracking -> u_h)
//             +-> 4 CorridorPlanner       (worker thread; lock-free latest corridor -> u_c)
//             +-> 5 Blender               (R_c(d) |u-u_h|^2 + (1-R_c(d)) |u-u_c|^2 + smoothing,
//             |                            hard limits and clearance constraints)
//             +-> 6 the motion guards     (in order: proxemics, approach, turn sweep, blind lead,
//             |                            stop zone)
//             +-> 7 SafetyMonitor.apply   (stop distance, decelerating stop) --> StepOutput
//
// Every stage votes for the status in its own slot; one merge with a documented priority table
// decides StepOutput::status (src/controller/step_status.hpp). The step's memory (the last
// command, the stop zone's hold) is explicit state, passed to the stages that read it.
//
// The study's loops: assisted = a command only while the push exceeds the threshold K, the
// therapist has unlocked motion, and nothing blocks the way (the blend's constraints);
// non_assisted = the push, limited to the motion limits, nothing else; follow = the follow
// target through the same blend. configure() may allocate and throws InputError; step() is
// noexcept and never waits for the planner thread; with the default blend.solver = exact it
// never allocates, with slsqp only inside nlopt_optimize: one malloc in a step whose blend asks
// SLSQP (StepOutput::solver_slsqp_called). The configuration is one tree
// (controller_config.hpp), read from one file by load_controller_config().
#include <memory>
#include <string>
#include <vector>

#include "walkmate/control/controller.hpp"
#include "walkmate/controller/controller_config.hpp"
#include "walkmate/intent/intent_estimator.hpp"
#include "walkmate/map/occupancy_grid.hpp"
#include "walkmate/planning/corridor.hpp"

namespace walkmate {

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
  /// Resets the bumper latch (the safety layer's, the only one; the head gesture does the same);
  /// false while a bumper is still pressed.
  bool reset_bumper_latch() noexcept;
  /// Follow mode: follows this track id / the nearest person behind the robot.
  bool designate_person(int track_id, double now) noexcept;
  int designate_nearest_person_behind(const Pose2& map_T_base, double now) noexcept;

  const SharedControllerConfig& config() const noexcept;
  /// What the parts were configured with (part_configs() of config()).
  const PartConfigs& parts() const noexcept;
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
