#pragma once
// What a therapist reads after a walking session: how far and how long the person walked, how
// they pushed (the study's push-pressure analysis), where the robot took over and why, stops,
// statuses, safety stops and heat. SI units, map frame, seconds from the session's first cycle.
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "walkmate/core/geometry.hpp"
#include "walkmate/core/modes.hpp"
#include "walkmate/core/status.hpp"

namespace walkmate::session {

/// Who walked, when and how: what the therapist's records need next to the figures. Set once,
/// outside the control loop (SessionRecorder::set_info).
struct SessionInfo {
  /// ISO 8601 UTC, "2026-12-19T09:30:00Z". Empty: the wall-clock time of the first cycle.
  std::string date;
  std::string patient_id;  ///< the therapist's id of the patient (empty: not given)
  std::string profile_id;  ///< the patient profile the controller ran with (empty: not given)
  ControlMode mode = ControlMode::assisted;
  /// The thermal stop's temperature (safety's ThermalConfig::stop_c, deg C); NaN: not given, the
  /// knee's temperature is then reported without its limit.
  double knee_temperature_limit_c = std::numeric_limits<double>::quiet_NaN();
};

/// One decimated point of the walked path.
struct PathPoint {
  double t = 0.0;           ///< s since the session started
  Vec2 position;            ///< map frame (localisation)
  double compliance = 1.0;  ///< the lowest R_c since the previous point (a takeover never hides)
  /// How much the robot steered since the previous point, 0..1: 0 when it did not take over,
  /// else its share (1 - R_c, or the part of the person's motion it changed; 1 for a safety stop).
  double robot_steering = 0.0;
  bool person_known = false;  ///< follow mode: the controller tracked the person at this point
  Vec2 person;                ///< ... at this map position (its estimate)
};

/// The nearest obstacle as the robot saw it (its own estimate, map frame): the footprint's
/// clearance carried along the direction the controller reported.
struct ObstacleSighting {
  bool known = false;
  Vec2 position;
  double clearance_m = 0.0;  ///< the footprint's clearance to it
};

/// Why the robot took over (the first reason seen in the episode).
enum class TakeoverReason { low_compliance, deviation, safety_status };
const char* to_string(TakeoverReason r) noexcept;

struct TakeoverEpisode {
  double start_s = 0.0;
  double duration_s = 0.0;
  Vec2 position;                ///< where it started (map)
  double min_compliance = 1.0;  ///< lowest R_c during the episode
  TakeoverReason reason = TakeoverReason::low_compliance;
  ObstacleSighting obstacle;  ///< what it steered round: the nearest obstacle at the lowest R_c
};

struct StopEpisode {
  double start_s = 0.0;
  double duration_s = 0.0;  ///< until walking again, or the end of the session
  Vec2 position;
};

/// One stop for a fault or for safety (a negative status): when, how long, where and, for a
/// safety stop, the nearest obstacle at its closest during the stop.
struct StatusEpisode {
  Status status = Status::ok;
  double start_s = 0.0;
  double duration_s = 0.0;
  Vec2 position;  ///< where the robot was when it began
  ObstacleSighting obstacle;
};

/// Time and entries of one status (or one safety-stop reason).
struct StatusTime {
  std::string name;  ///< to_string(Status)
  int code = 0;
  double seconds = 0.0;
  int episodes = 0;  ///< entries into this status (a return within merge_gap_s is the same one)
};

struct SessionSummary {
  SessionInfo info;  ///< info.date is filled (the first cycle's time when not given)

  // --- walking --------------------------------------------------------------------------------
  double session_time_s = 0.0;          ///< first to last cycle, recording pauses excluded
  double walking_time_s = 0.0;          ///< time with measured speed above moving_speed_mps
  double distance_m = 0.0;              ///< odometry speed integrated over the walking time
  double mean_walking_speed_mps = 0.0;  ///< distance / walking time
  double max_speed_mps = 0.0;
  int stops = 0;                ///< moving -> still episodes of at least min_stop_s
  double stopped_time_s = 0.0;  ///< total duration of those stops
  double mean_stop_s = 0.0;
  double longest_stop_s = 0.0;

  // --- pushes ---------------------------------------------------------------------------------
  int pushes = 0;  ///< push episodes
  double pushing_time_s = 0.0;
  double mean_push_s = 0.0;        ///< mean episode duration
  double mean_push_force_n = 0.0;  ///< time-weighted over the pushing time
  double push_force_std_n = 0.0;   ///< time-weighted standard deviation (the spread)
  double max_push_force_n = 0.0;
  double push_force_p50_n = 0.0;  ///< median and 90th percentile (1 N bins, time-weighted)
  double push_force_p90_n = 0.0;

  // --- takeovers ------------------------------------------------------------------------------
  int takeovers = 0;
  double takeover_time_s = 0.0;
  double mean_compliance = 1.0;                    ///< time-weighted R_c over the session
  /// Time the robot steered strongly: R_c below takeover_compliance while the person moved
  /// toward the obstacle (the robot had more than half of the say).
  double strong_steering_time_s = 0.0;
  double min_takeover_compliance = 1.0;  ///< the lowest R_c during any takeover
  std::vector<TakeoverEpisode> takeover_episodes;  ///< the first episode_capacity
  std::vector<StopEpisode> stop_episodes;          ///< the first episode_capacity

  // --- statuses, safety, heat -----------------------------------------------------------------
  std::vector<StatusTime> statuses;      ///< every status seen, by code (normal first)
  std::vector<StatusTime> safety_stops;  ///< the safety statuses (-2xx) seen
  std::vector<StatusTime> fault_stops;   ///< other negative statuses seen (inputs, perception...)
  std::vector<StatusEpisode> status_episodes;  ///< safety and fault stops, in time order (the first episode_capacity)
  int thermal_stops = 0;                 ///< thermal_stop episodes
  double thermal_stop_s = 0.0;
  int thermal_limited = 0;  ///< status limited episodes (thermal or speed guard)
  double thermal_limited_s = 0.0;
  int thermal_warnings = 0;  ///< intent thermal warning episodes (when given)
  double thermal_warning_s = 0.0;
  double ask_less_load_s = 0.0;  ///< intent asked the person to lean less (when given)
  bool knee_temperature_known = false;
  double max_knee_temperature_c = 0.0;  ///< hottest leg joint (deg C)
  double max_knee_temperature_t_s = 0.0;

  // --- clearance ------------------------------------------------------------------------------
  bool clearance_known = false;
  double min_clearance_m = 0.0;  ///< the controller's footprint clearance d
  double min_clearance_t_s = 0.0;
  Vec2 min_clearance_position;

  // --- what was around -------------------------------------------------------------------------
  /// The nearest obstacle, sampled with the path while it was within obstacle_near_m (the
  /// robot's estimate: walls, furniture, people; thinned like the path when full).
  std::vector<Vec2> obstacles_near;
  double person_tracked_s = 0.0;  ///< follow mode: time the controller tracked the person

  std::vector<PathPoint> path;
  double path_spacing_m = 0.0;  ///< the spacing in use at the end (doubles when full)
  std::size_t cycles = 0;
  std::size_t pauses = 0;            ///< cycle gaps longer than max_gap_s
  std::size_t dropped_episodes = 0;  ///< episodes counted but whose places were not kept
};

}  // namespace walkmate::session
