#pragma once
// Outcome of a control step (and of other real-time calls). Non-negative values are normal
// operation; negative values mean the robot is being brought to a safe stop (or is held
// stopped) because of a fault, grouped by the stage that found it:
//   -1xx input, -2xx safety, -3xx perception, -4xx planning, -5xx optimisation, -6xx setup.
// Every code is documented at its definition and in to_string()/describe().
#include <cstdint>

namespace walkmate {

enum class Status : std::int16_t {
  // --- normal operation (>= 0) ---------------------------------------------------------------
  ok = 0,                 ///< A command was computed and is being executed.
  finished = 1,           ///< The walking course (route) is complete; the robot holds still.
  idle = 2,               ///< Nobody pushes (below the push threshold): the robot holds still.
  locked = 3,             ///< The therapist has locked motion; the robot holds still.
  waiting_for_person = 4, ///< Follow mode: the person stopped or is out of reach; the robot waits.
  searching_person = 5,   ///< Follow mode: the track is lost; slowing down and turning to look.
  limited = 6,            ///< A command was computed but the thermal or speed guard reduced it.
  giving_way = 7,         ///< Follow mode: a person comes near; the robot moves out of their way.
  no_corridor = 8,        ///< The planner finds no corridor to the goal: the robot goes with the
                          ///< push's safe part (or the follow law), with no guidance round obstacles.

  // --- input (-1xx): stale, missing or invalid data from a source ----------------------------
  input_stale_odometry = -101,  ///< No fresh base pose/odometry within its timeout.
  input_stale_laser = -102,     ///< No fresh laser frame within its timeout.
  input_stale_sonar = -103,     ///< No fresh sonar reading within its timeout.
  input_stale_joints = -104,    ///< No fresh joint signals within their timeout.
  input_stale_touch = -105,     ///< No fresh touch/bumper states within their timeout.
  input_stale_person = -106,    ///< Follow mode: the external person pose is stale.
  input_invalid_odometry = -111,///< The base pose or velocity is not finite.
  input_invalid_laser = -112,   ///< A laser frame has a wrong size or values that are not finite.
  input_invalid_sonar = -113,   ///< A sonar reading is negative or not finite.
  input_invalid_joints = -114,  ///< A joint signal is not finite or outside its physical range.
  input_invalid_time = -115,    ///< The step time is not finite or went backwards.
  input_frozen_joints = -116,   ///< A joint sensor repeats the exact same value for too long.

  // --- safety (-2xx) ---------------------------------------------------------------------------
  bumper_latched = -201,        ///< A bumper was pressed; stopped until the therapist resets.
  obstacle_too_close = -202,    ///< Clearance is below the stop distance in the way of motion.
  thermal_stop = -203,          ///< A leg joint reached its temperature limit: motion forbidden.
  collision_predicted = -204,   ///< Every admissible command leads into contact: stopping.
  way_blocked = -205,           ///< Something the map does not hold stands in the stop zone ahead: stopped until it clears.
  blind_way_blocked = -206,     ///< Driving where no laser sees (the back leads), the sonar there hears something close: stopped short of it.
  person_too_close = -207,      ///< Follow mode: a person is closer than the proxemic minimum and no way out keeps everyone off.

  // --- perception (-3xx) -----------------------------------------------------------------------
  perception_no_map = -301,     ///< Neither a prior map nor any sensor data is available.
  perception_outside_map = -302,///< The robot's pose is outside the mapped region.

  // --- planning (-4xx) -------------------------------------------------------------------------
  planning_no_path = -401,      ///< The planner's own result: no path to the goal within its budget. The
                                ///< step does not stop for it: it reports no_corridor and goes on.
  planning_goal_invalid = -402, ///< The planner's own result: the route point or look-ahead goal is in an
                                ///< obstacle (the step reports no_corridor).

  // --- optimisation (-5xx) ---------------------------------------------------------------------
  optimisation_failed = -501,   ///< Solver and projection both failed: decelerating to a stop.

  // --- setup (-6xx) ----------------------------------------------------------------------------
  not_configured = -601,        ///< step() was called before a successful configure().
};

/// True for normal operation (>= 0).
constexpr bool is_ok(Status s) noexcept { return static_cast<int>(s) >= 0; }
/// The stage group of a fault: 1 input, 2 safety, 3 perception, 4 planning, 5 optimisation,
/// 6 setup; 0 for normal operation.
constexpr int stage_of(Status s) noexcept { return is_ok(s) ? 0 : -static_cast<int>(s) / 100; }
/// The enumerator's name, e.g. "input_stale_laser". Never null.
const char* to_string(Status s) noexcept;
/// One sentence for people: what happened and what the robot does. Never null.
const char* describe(Status s) noexcept;

}  // namespace walkmate
