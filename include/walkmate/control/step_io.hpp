#pragma once
// Inputs and outputs of the real-time control step (after Ruckig's input/output parameters and
// Nav2's collision monitor): plain structs, fixed capacity, every input stamped per source.
#include <cstdint>

#include "walkmate/core/geometry.hpp"
#include "walkmate/core/sensor_data.hpp"
#include "walkmate/core/stamped.hpp"
#include "walkmate/core/status.hpp"

namespace walkmate {

struct StepInput {
  double now = 0.0;                      ///< controller clock (s); must increase step to step
  Stamped<Pose2> map_T_base;             ///< the base's pose in the map frame (localisation)
  Stamped<Twist2> base_velocity;         ///< measured base velocity, base frame (odometry)
  SensorFrame sensors;                   ///< lasers, sonars, bumpers, infrared, touch
  Stamped<JointSignals> joints;          ///< the joints that carry the push, and the knee's heat
  Stamped<PersonObservation> person;     ///< follow mode: an external tracker's person (optional)
};

/// Which hard constraint shaped the command (the tightest one, when several were active).
enum class ActiveConstraint : std::uint8_t {
  none = 0,
  speed,              ///< |v| <= max_speed (or a guard's reduced limit)
  acceleration,       ///< |u - u_prev| <= max_accel * dt
  obstacle_direction, ///< motion toward the nearest obstacle <= R_c(d) times the person's
  clearance,          ///< predicted clearance over the horizon >= stop distance
  backward,           ///< backward motion is switched off
  lateral,            ///< lateral motion is replaced by turning
  stop,               ///< the command is a (decelerating) stop
  stop_zone,          ///< an unmapped obstacle in the lane ahead: a (decelerating) stop
  proxemics,          ///< follow mode: motion toward the followed person (FollowConfig)
  approach,           ///< follow mode: the lane along the command is shorter than its stopping zone
  blind_lead,         ///< toward where no laser sees: held to what the sonar there can stop for
};
const char* to_string(ActiveConstraint c) noexcept;

/// What was used when the solver's answer could not be trusted.
enum class Fallback : std::uint8_t {
  none = 0,     ///< the solver's answer met every constraint
  projection,   ///< the solver failed or violated a constraint; an exact projection was used
  safe_stop,    ///< no admissible command; decelerating at the limit
};
const char* to_string(Fallback f) noexcept;

/// Follow mode: the followed person as the controller estimates them (left at the defaults in
/// the pushed modes). What a clinician's display shows, and what the benchmark scores the
/// tracking by against the simulator's ground truth.
struct FollowedPersonOutput {
  int track_id = 0;       ///< the followed track; 0 while nobody is designated
  bool tracking = false;  ///< the track is being updated (false: lost, or nobody designated)
  Vec2 position;          ///< map frame (m), predicted to this cycle (once lost, for at most the
                          ///< target's prediction horizon past the last measurement)
};

struct StepOutput {
  Twist2 command;                ///< base frame; always within every limit
  Status status = Status::not_configured;
  // --- diagnostics a clinician or an engineer wants --------------------------------------------
  double compliance = 1.0;       ///< R_c(d) used this cycle
  double clearance_m = 0.0;      ///< d: distance from the footprint to the nearest obstacle
  Vec2 obstacle_direction;       ///< unit vector (base frame) toward the nearest obstacle
  Twist2 intent;                 ///< the person's intended motion u_h (or the follow target's)
  double intent_confidence = 0.0;
  double push_force_n = 0.0;     ///< estimated push magnitude (N), 0 in follow mode
  Vec2 push_force;               ///< estimated planar push at the contact (base frame, N)
  Twist2 corridor_suggestion;    ///< u_c, the corridor's suggested motion
  bool corridor_valid = false;   ///< u_c is the corridor's lead (else the push's safe part)
  Vec2 corridor_carrot;          ///< map frame: the corridor's carrot, while there is a corridor
  ActiveConstraint active_constraint = ActiveConstraint::none;
  Fallback fallback = Fallback::none;
  int solver_evaluations = 0;
  bool solver_slsqp_called = false;  ///< the blend asked NLopt's SLSQP (its one malloc this step)
  double step_duration_s = 0.0;  ///< wall-clock time of this step
  FollowedPersonOutput followed_person;
};

}  // namespace walkmate
