#include "walkmate/core/status.hpp"

namespace walkmate {

namespace {
struct StatusText {
  Status status;
  const char* name;
  const char* description;
};

// One table so that the name and the description can never drift apart.
constexpr StatusText kTexts[] = {
    {Status::ok, "ok", "a command was computed and is being executed"},
    {Status::finished, "finished", "the walking course is complete; the robot holds still"},
    {Status::idle, "idle", "nobody is pushing; the robot holds still"},
    {Status::locked, "locked", "the therapist has locked motion; the robot holds still"},
    {Status::waiting_for_person, "waiting_for_person", "follow mode: waiting for the person"},
    {Status::searching_person, "searching_person", "follow mode: the person is lost; slowing down and looking"},
    {Status::limited, "limited", "moving, with speed reduced by a guard (thermal or speed)"},
    {Status::giving_way, "giving_way", "follow mode: a person comes near; moving out of their way"},
    {Status::no_corridor, "no_corridor",
     "the planner finds no way to the goal: moving with the safe part of the push, without guidance"},
    {Status::input_stale_odometry, "input_stale_odometry", "no fresh odometry: stopping"},
    {Status::input_stale_laser, "input_stale_laser", "no fresh laser data: stopping"},
    {Status::input_stale_sonar, "input_stale_sonar", "no fresh sonar data: stopping"},
    {Status::input_stale_joints, "input_stale_joints", "no fresh joint signals: stopping"},
    {Status::input_stale_touch, "input_stale_touch", "no fresh touch or bumper states: stopping"},
    {Status::input_stale_person, "input_stale_person", "the external person pose is stale: stopping"},
    {Status::input_invalid_odometry, "input_invalid_odometry", "odometry is not finite: stopping"},
    {Status::input_invalid_laser, "input_invalid_laser", "a laser frame is malformed or not finite: stopping"},
    {Status::input_invalid_sonar, "input_invalid_sonar", "a sonar reading is invalid: stopping"},
    {Status::input_invalid_joints, "input_invalid_joints", "a joint signal is invalid: stopping"},
    {Status::input_invalid_time, "input_invalid_time", "the step time is not finite or went backwards: stopping"},
    {Status::input_frozen_joints, "input_frozen_joints", "a joint sensor is frozen: stopping"},
    {Status::bumper_latched, "bumper_latched", "a bumper was pressed: stopped until the therapist resets"},
    {Status::obstacle_too_close, "obstacle_too_close", "an obstacle is inside the stop distance: stopping"},
    {Status::way_blocked, "way_blocked", "something not in the map stands in the way ahead: stopped until it clears"},
    {Status::blind_way_blocked, "blind_way_blocked",
     "the robot's back leads and its back sonar hears something close behind: stopped short of it; turn the robot "
     "so it can see, or clear the way"},
    {Status::person_too_close, "person_too_close",
     "follow mode: people are too close on every side; moving as far out of their way as possible"},
    {Status::thermal_stop, "thermal_stop", "a leg joint is too hot: motion forbidden until it cools"},
    {Status::collision_predicted, "collision_predicted", "every admissible command leads into contact: stopping"},
    {Status::perception_no_map, "perception_no_map", "no map and no sensor data: stopping"},
    {Status::perception_outside_map, "perception_outside_map", "the robot is outside the mapped region: stopping"},
    {Status::planning_no_path, "planning_no_path", "the planner found no path to the goal within its budget"},
    {Status::planning_goal_invalid, "planning_goal_invalid", "the planner's goal lies in an obstacle"},
    {Status::optimisation_failed, "optimisation_failed", "the blend could not be solved: decelerating to a stop"},
    {Status::not_configured, "not_configured", "step() called before configure(): stopping"},
};

const StatusText* find(Status s) noexcept {
  for (const auto& t : kTexts) {
    if (t.status == s) return &t;
  }
  return nullptr;
}
}  // namespace

const char* to_string(Status s) noexcept {
  const StatusText* t = find(s);
  return t ? t->name : "unknown_status";
}

const char* describe(Status s) noexcept {
  const StatusText* t = find(s);
  return t ? t->description : "unknown status code";
}

}  // namespace walkmate
