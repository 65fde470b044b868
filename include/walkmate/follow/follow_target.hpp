#pragma once
// The follow law: from the followed person's estimate and the robot's pose, the base twist u_h
// the blender takes as the "person's intent" in follow mode (method.md finding 5: a crutch user
// who cannot push; the robot walks close by, ahead and to the side, with no contact).
//
// The robot keeps a place fixed to the person's walking direction: ahead_m in front and
// lateral_m to the side away from the crutch, so it never stands in the person's way. It goes at
// the person's pace (the person's velocity as feed-forward plus a proportional pull to the
// place), waits when the person stops, never moves toward the person inside the proxemic
// minimum, and turns so the person stays in one of the side lasers. Distances are measured
// from the base origin to the person's estimated centre.
//
// configure() throws InputError; compute() is noexcept and allocation-free.
#include <string>

#include "walkmate/core/geometry.hpp"
#include "walkmate/core/status.hpp"
#include "walkmate/follow/followed_person.hpp"

namespace walkmate {

enum class CrutchSide : unsigned char { right = 0, left = 1 };

struct FollowConfig {
  /// The hand that holds the crutch; the robot walks on the other side.
  CrutchSide crutch_side = CrutchSide::right;
  /// The place relative to the person's walking direction (m): 0.4 ahead, 0.9 to the free side
  /// (0.98 m away). From there the person is seen about 114 deg to the robot's side, inside
  /// Pepper's side laser wedge (70.7-130.7 deg), and the robot is outside the person's path.
  double ahead_m = 0.4;
  double lateral_m = 0.9;
  /// The follow band (m): inside it while walking; the metrics report the in-band fraction.
  double band_min_m = 0.7;
  double band_max_m = 1.5;
  /// Never closer: inside this distance the command has no component toward the person (m).
  /// Between it and band_min_m the approach speed is scaled down linearly.
  double proxemic_min_m = 0.5;
  /// Proportional gain of the pull toward the place (1/s).
  double position_gain = 0.8;
  /// Yaw gain (1/s).
  double yaw_gain = 1.5;
  /// The bearing (base frame) at which the robot keeps the person, mirrored to the person's
  /// side: 100.7 deg is the centre of Pepper's side lasers.
  double person_bearing_rad = 1.75728;
  /// The person counts as stopped below stop_speed and as walking again above walk_speed (m/s;
  /// hysteresis against a tracker's jitter).
  double stop_speed_mps = 0.12;
  double walk_speed_mps = 0.25;
  /// Command limits (the blender applies the final ones; these keep u_h plausible).
  double max_speed_mps = 0.35;
  double max_omega_rps = 1.0;
  /// Losing the person: decelerate at this rate to a stop (m/s^2), then turn to face the last
  /// seen position.
  double lost_decel_mps2 = 0.3;
};

/// Empty when valid; else "follow.<key> = value: rule".
std::string check(const FollowConfig& c);

/// What compute() reports besides the twist (diagnostics and metrics).
struct FollowDiagnostics {
  Vec2 place;                ///< the target place (map frame)
  double distance_m = 0.0;   ///< base origin to the person's estimated centre
  double heading_rad = 0.0;  ///< the person's walking direction used (map frame)
  bool person_walking = false;
  bool in_band = false;
};

class FollowTarget {
 public:
  void configure(const FollowConfig& config);
  const FollowConfig& config() const noexcept { return config_; }
  /// Forgets the person's heading and the last command (a new follow session).
  void reset(const Pose2& map_T_base) noexcept;

  /// The desired base twist u_h (base frame) for this cycle, given the target manager's state:
  ///  - tracking: ok while following, waiting_for_person when the person stands (or lags
  ///    behind the band) and the robot waits;
  ///  - lost: searching_person, decelerating to a stop, then turning toward the last seen
  ///    position; following resumes when the target is tracked again;
  ///  - none: searching_person with a decelerating stop (nobody to follow).
  /// input_invalid_time for a non-finite or backward now, input_invalid_odometry for a
  /// non-finite pose (both with a zero twist).
  Status compute(double now, const Pose2& map_T_base, const FollowedPerson& target, Twist2& u_h) noexcept;
  const FollowDiagnostics& diagnostics() const noexcept { return diag_; }

 private:
  Twist2 follow(const Pose2& map_T_base, const TargetEstimate& person, Status& status) noexcept;
  Twist2 search(double dt, const Pose2& map_T_base, Vec2 last_seen, bool turn) noexcept;
  double yaw_rate_toward(double yaw_error) const noexcept;

  FollowConfig config_;
  FollowDiagnostics diag_;
  double heading_ = 0.0;       // the person's last walking direction (map frame)
  bool heading_known_ = false;
  bool walking_ = false;
  Twist2 last_;                // last command (base frame), for the decelerating stop
  double last_time_ = 0.0;
  bool have_time_ = false;
};

}  // namespace walkmate
