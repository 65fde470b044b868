#pragma once
// The guards that check the blend's command before the safety layer's last word, in order, each
// with its action (after Nav2's collision monitor, whose polygons each stop, slow or limit):
//
//   guard        modes             acts when                              action
//   proxemics    follow            someone tracked would come nearer      change the velocity to give way
//                                  than the proxemic minimum
//   approach     follow            the free lane along the command is     slow to the lane's speed
//                                  shorter than its stopping zone
//   turn sweep   assisted, follow  turning would swing the shell inside   drop the turn, keep the translation
//                                  the stop distance within 0.5 s
//   leave only   assisted          inside the stop distance, a            drop the translation
//                                  translation brings the shell nearer
//                                  within 0.5 s
//   blind lead   assisted          the base's back leads where no laser   hold that component to what the
//                                  sees                                   back sonar can stop for
//   stop zone    assisted          an unmapped obstacle appears in the    stop until the lane clears, or
//                                  lane ahead                             (once it proved static) until the
//                                                                         corridor leads round it
//
// A later guard sees the command the earlier ones left. Every guard is noexcept and
// allocation-free.
#include "controller/step_status.hpp"
#include "walkmate/clearance/footprint.hpp"
#include "walkmate/clearance/local_clearance_map.hpp"
#include "walkmate/control/step_io.hpp"
#include "walkmate/controller/controller_config.hpp"
#include "walkmate/follow/follower.hpp"
#include "walkmate/planning/corridor.hpp"

namespace walkmate {

/// What the guards may read this cycle (and the stop zone's memory).
struct GuardScene {
  const SharedControllerConfig& config;
  const LocalClearanceMap& clearance;
  const Footprint& footprint;
  const SensorFrame& sensors;
  const Follower* follower = nullptr;  ///< follow mode only
  double now = 0.0;
  bool pose_ok = false;     ///< map_T_base is fresh and finite (no guard acts without it)
  Pose2 map_T_base;
  Twist2 u_h;               ///< what the person wants (base frame)
  Twist2 u_c;               ///< the corridor's suggestion (base frame)
  bool corridor_valid = false;
  const Corridor* corridor = nullptr;  ///< the corridor u_c comes from, when it leads
  CorridorProjection projection;       ///< the base's projection on it
  Twist2 last_command;      ///< what the base was sent last cycle (base frame)
  double clearance_m = 1e9; ///< d, as perception has it this cycle
  KeepOff wall;             ///< the nearest obstacle's hard limit, which giving way must not break
  bool blended = false;     ///< the command comes from the blend (the source wants motion, no stop)
  bool wants_motion = false;
  bool* way_blocked = nullptr;  ///< the stop zone's memory across cycles (the step's)
};

/// Runs every guard of `mode`, in the table's order, on `proposed` (base frame). `constraint`
/// becomes the last acting guard's; each guard's status goes to its slot in `votes`.
void run_motion_guards(ControlMode mode, GuardScene& scene, Twist2& proposed, ActiveConstraint& constraint,
                       StatusVotes& votes) noexcept;

}  // namespace walkmate
