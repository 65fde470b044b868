#pragma once
// What StepOutput::status says when several stages have something to report in one cycle.
// Each stage votes in its own slot; merge_status() walks the priority table: the first fault
// (a negative status: the robot is being stopped) in fault order, else the first notice (a
// non-zero normal status) in notice order, else ok.
//
//   faults, highest first            notices, highest first
//   1 safety stop  (assess)          1 proxemics    giving_way
//   2 source       (intent/follow)   2 blend        limited
//   3 proxemics    person_too_close  3 source       idle, locked, waiting/searching_person
//   4 blend        collision_predicted, optimisation_failed
//                                    4 safety       limited
//   5 blind lead   blind_way_blocked 5 corridor     no_corridor
//   6 stop zone    way_blocked       6 route        finished
//   7 applied      obstacle_too_close (the safety layer's last word)
//
// A fault outranks every notice because the robot is stopping for it; among faults the stage
// nearer the sensors names the cause (a stale laser explains a stop better than the blend's
// collision_predicted it leads to). Among notices what the robot does right now (giving way,
// slowing) comes before the person's state and the route's.
#include "walkmate/core/status.hpp"

namespace walkmate {

/// One slot per stage that can report; Status::ok where a stage has nothing to say.
struct StatusVotes {
  Status safety = Status::ok;      ///< SafetyMonitor::assess: a stop fault, limited or ok
  Status source = Status::ok;      ///< the intent source: idle, locked, waiting, searching or a fault
  Status proxemics = Status::ok;   ///< follow mode's proxemic guard: giving_way, person_too_close
  Status blend = Status::ok;       ///< the blend: limited, collision_predicted, optimisation_failed
  Status blind_lead = Status::ok;  ///< blind_way_blocked
  Status stop_zone = Status::ok;   ///< way_blocked
  Status applied = Status::ok;     ///< SafetyMonitor::apply: obstacle_too_close
  Status corridor = Status::ok;    ///< no_corridor (the planner found none; the step went on without)
  Status route = Status::ok;       ///< finished (the pushed modes' course is complete)
};

/// The status of the cycle, by the table above. noexcept, no allocation.
Status merge_status(const StatusVotes& votes) noexcept;

}  // namespace walkmate
