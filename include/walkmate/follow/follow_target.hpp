#pragma once
// The follow law: from the followed person's estimate and the robot's pose, the base twist u_h
// the blender takes as the "person's intent" in follow mode (docs/method.md finding 5: a crutch user
// who cannot push; the robot walks close by, ahead and to the side, with no contact).
//
// The robot keeps a place fixed to the person's walking direction: ahead_m in front and
// lateral_m to the side away from the crutch, so it never stands in the person's way. Beside a
// wall the place narrows toward the person (down to min_lateral_m, further ahead so the distance
// stays) and, where even that does not fit (a doorway, a 1.6 m corridor), the robot leads on the
// person's line; a place must be free in the prior map and in sight of the person. It goes at
// the person's pace (the person's velocity as feed-forward plus a proportional pull to the
// place), waits when the person stops, never moves toward the person inside the proxemic
// minimum, and turns so the person stays in one of the side lasers and, while it moves, its
// direction of travel in the front one (Pepper's lasers leave a blind gap between them).
//
// Distances to the person are measured from the base footprint to the person's estimated
// centre, as the benchmark's follow metrics measure them (docs/scenarios.md, "follow"); the
// place's offsets (ahead_m, lateral_m) are from the person's centre to the base origin.
//
// configure() throws InputError; compute() is noexcept and allocation-free.
#include <memory>
#include <string>

#include "walkmate/clearance/distance_field.hpp"
#include "walkmate/clearance/footprint.hpp"
#include "walkmate/core/geometry.hpp"
#include "walkmate/core/limits.hpp"
#include "walkmate/core/status.hpp"
#include "walkmate/follow/followed_person.hpp"

namespace walkmate {

enum class CrutchSide : unsigned char { right = 0, left = 1 };

struct FollowConfig {
  /// The hand that holds the crutch; the robot walks on the other side.
  CrutchSide crutch_side = CrutchSide::right;
  /// The place relative to the person's walking direction (m, person's centre to base origin):
  /// 0.95 ahead, 1.0 to the free side. The footprint is then about 1.14 m from the person's
  /// centre, at the band's middle (1.1 m). With 0.7 ahead (0.95 m) a person walking up to a
  /// robot held back by a wall or a passer-by left the band within a second. The
  /// person is seen to the robot's side (Pepper's side laser wedge is 70.7-130.7 deg, and the
  /// robot turns to bring them to its centre), and the robot is off the person's path.
  double ahead_m = 0.95;
  double lateral_m = 1.0;
  /// Beside a wall the place's side offset narrows to this (m), moving ahead to keep the
  /// distance: 0.55 leaves a hand's width between a 0.25 m person and Pepper's 0.237 m half-width.
  double min_lateral_m = 0.55;
  /// A place is usable when the prior map is this free around it (m): Pepper's circumscribed
  /// radius, 0.257 m, plus a margin.
  double place_clearance_m = 0.35;
  /// The follow band (m, footprint to the person's centre): inside it while walking; the
  /// metrics report the in-band fraction.
  double band_min_m = 0.7;
  double band_max_m = 1.5;
  /// Never closer (m): the command's component toward the person is limited to what the base
  /// can brake from (at max_accel) before an edge: band_min_m while nobody else is near
  /// (set_passers_by_near()), this one with passers-by near, where the room between the two is
  /// the blend's to slide aside into. The blend holds the rule as a hard constraint too, so
  /// that its slide along an obstacle cannot carry the base toward the person either.
  double proxemic_min_m = 0.5;
  /// The proxemic guard (ProxemicGuard) keeps every tracked person, the followed one included,
  /// proxemic_min_m plus this margin from the footprint (m): the margin covers the tracker's
  /// error on a person's centre (0.05-0.1 m mean, up to 0.17 m at the 95th percentile).
  double proxemic_margin_m = 0.1;
  /// ... over this horizon (s), each person assumed to keep their pace: a meeting further ahead
  /// is not yet avoided. The base changes its velocity at only 0.3 m/s^2, so the guard must
  /// start giving way well before the meeting; Pepper's lasers confirm a person at about 2.5 m,
  /// which a longer horizon cannot bring forward.
  double proxemic_horizon_s = 3.0;
  /// The guard gives way to a passer-by only while they walk at the robot at least this fast
  /// (m/s): slower ones (a crowd milling round the robot) are obstacles the blend keeps its
  /// stop distance from, and yielding to each of them would walk the robot away from the person
  /// it follows.
  double passer_by_yield_speed_mps = 0.3;
  /// Proportional gain of the pull toward the place (1/s).
  double position_gain = 0.8;
  /// Yaw gain (1/s).
  double yaw_gain = 1.5;
  /// The bearing (base frame) at which the robot keeps the person, mirrored to the person's
  /// side: 100.7 deg is the centre of Pepper's side lasers.
  double person_bearing_rad = 1.75728;
  /// While the robot moves, it turns up to this far off person_bearing (rad) to keep its
  /// direction of travel (set_travel()) within travel_view_rad of its nose: Pepper's lasers
  /// leave 30-70.7 deg blind on each side of the front one, and a robot sliding diagonally at
  /// walking pace into that gap met passers-by it could not see (every Willow crowd contact).
  /// 20 deg keeps the person 10 deg inside the side laser's 60 deg wedge; 0 always turns the
  /// person to the centre. Where no turn within it brings the travel into the front view (the
  /// travel within 40 deg of the person's bearing), the travel is kept in the person's side
  /// laser instead, if it fits there.
  double person_bearing_slack_rad = 0.349066;
  /// Half the front view the travel direction is kept in (rad): the front laser's 30 deg less a
  /// margin of 10 deg.
  double travel_view_rad = 0.349066;
  /// The turn toward the travel direction starts at travel_view_min_speed and is whole from
  /// travel_view_full_speed up (m/s), in proportion between: the blind gaps matter at walking
  /// pace, and turning at creeping speeds beside walls takes the base out of the band.
  double travel_view_min_speed_mps = 0.15;
  double travel_view_full_speed_mps = 0.3;
  /// The person counts as stopped below stop_speed and as walking again above walk_speed (m/s;
  /// hysteresis against a tracker's jitter). walk_speed is below a slow crutch walker's pace
  /// (0.19-0.25 m/s): at 0.25 a person setting off after a rest was taken as still standing,
  /// and the robot, holding still inside the band, let them walk up to it.
  double stop_speed_mps = 0.08;
  double walk_speed_mps = 0.15;
  /// Losing the person: decelerate at this rate to a stop (m/s^2), then turn to face the last
  /// seen position.
  double lost_decel_mps2 = 0.3;
};

/// Empty when valid; else "follow.<key> = value: rule".
std::string check(const FollowConfig& c);

/// Which place compute() chose (see FollowConfig).
enum class FollowPlace : unsigned char {
  beside = 0,    ///< the configured place, ahead and to the free side
  narrowed = 1,  ///< closer to the person's side (a wall on the free side)
  leading = 2,   ///< ahead on the person's line (no room beside them)
  held = 3,      ///< no candidate fits: the last usable place is kept
};
const char* to_string(FollowPlace p) noexcept;

/// What compute() reports besides the twist (diagnostics and metrics).
struct FollowDiagnostics {
  Vec2 place;                ///< the target place (map frame)
  FollowPlace place_kind = FollowPlace::beside;
  double distance_m = 0.0;   ///< base footprint to the person's estimated centre
  double heading_rad = 0.0;  ///< the person's walking direction used (map frame)
  /// The speed the law wants before the proxemic rule (m/s): the pace a corridor's detour goes at.
  double pace_mps = 0.0;
  bool person_walking = false;
  bool in_band = false;
};

class FollowTarget {
 public:
  /// limits: the command limits u_h keeps to (the blender applies the final ones; these keep
  /// u_h plausible): the controller's motion limits.
  void configure(const FollowConfig& config, const MotionLimits& limits = MotionLimits{});
  const FollowConfig& config() const noexcept { return config_; }
  const MotionLimits& limits() const noexcept { return limits_; }
  /// The base's footprint (distances to the person are measured from it; default Pepper's
  /// shell) and the prior map's distance field the places are checked in (none: every place is
  /// usable). Setup side; compute() only reads them.
  void set_geometry(const Footprint& footprint, std::shared_ptr<const DistanceField> prior);
  /// Distance from the footprint at map_T_base to the map point p (0 inside).
  double footprint_distance(const Pose2& map_T_base, Vec2 p) const noexcept;
  /// Forgets the person's heading and the last command (a new follow session).
  void reset(const Pose2& map_T_base) noexcept;

  /// The desired base twist u_h (base frame) for this cycle, given the target manager's state:
  ///  - tracking: ok while following, waiting_for_person when the person stands (or lags
  ///    behind the band) and the robot waits;
  ///  - lost: searching_person, decelerating to a stop, then turning toward where the person
  ///    should be by now (FollowedPerson::predicted_position: the last seen position carried
  ///    on at their last pace for a short horizon); following resumes when the target is
  ///    tracked again;
  ///  - none: searching_person with a decelerating stop (nobody to follow).
  /// input_invalid_time for a non-finite or backward now, input_invalid_odometry for a
  /// non-finite pose (both with a zero twist).
  Status compute(double now, const Pose2& map_T_base, const FollowedPerson& target, Twist2& u_h) noexcept;
  /// The base's planar motion now (map frame, m/s): the last command sent. The heading keeps
  /// this direction of travel in the front view (person_bearing_slack_rad); until it is given,
  /// the law's own velocity stands for it. The blend's detours round obstacles make the two
  /// differ by up to 90 deg, and it is the base's motion that runs into what it cannot see.
  /// Whether a tracked passer-by is near enough to meet the base within the proxemic guard's
  /// horizon (the Follower tells, each step): the proxemic rule then keeps the person at
  /// proxemic_min_m instead of band_min_m.
  void set_passers_by_near(bool near) noexcept { passers_by_near_ = near; }
  bool passers_by_near() const noexcept { return passers_by_near_; }
  void set_travel(Vec2 v_map) noexcept {
    travel_ = v_map;
    have_travel_ = true;
  }
  const FollowDiagnostics& diagnostics() const noexcept { return diag_; }
  /// The proxemic rule compute() applies, for any planar velocity (map frame): toward the
  /// followed person no faster than the base can brake from before the edge the rule keeps
  /// (FollowConfig::proxemic_min_m), none inside it. The controller applies it to a corridor's detour too, and the blend holds it as
  /// a half-plane (proxemic_limit()). Passers-by are the corridor's and the blend's (live
  /// obstacles), as in the pushed mode.
  Vec2 proxemics(const Pose2& map_T_base, Vec2 v_map, const FollowedPerson& target) const noexcept;
  /// The same rule as a half-plane (for the blend): the component of any command along
  /// toward_map (unit, map frame, toward the followed person's estimate) is at most allowed
  /// (m/s). False when nobody is designated.
  bool proxemic_limit(const Pose2& map_T_base, const FollowedPerson& target, Vec2& toward_map, double& allowed) const noexcept;

 private:
  Twist2 follow(const Pose2& map_T_base, const TargetEstimate& person, Status& status) noexcept;
  Vec2 keep_off(Vec2 v, Vec2 to_person, double d) const noexcept;
  double allowed_toward(double d) const noexcept;
  Twist2 search(double dt, const Pose2& map_T_base, Vec2 last_seen, bool turn) noexcept;
  double yaw_rate_toward(double yaw_error) const noexcept;
  Vec2 choose_place(Vec2 person, double side) noexcept;
  bool place_usable(Vec2 person, Vec2 place) const noexcept;

  FollowConfig config_;
  MotionLimits limits_;
  Footprint footprint_;
  std::shared_ptr<const DistanceField> prior_;
  Vec2 held_place_;
  bool have_place_ = false;
  Vec2 travel_;  // see set_travel()
  bool have_travel_ = false;
  bool passers_by_near_ = false;  // see set_passers_by_near()
  FollowDiagnostics diag_;
  double heading_ = 0.0;       // the person's last walking direction (map frame)
  bool heading_known_ = false;
  bool walking_ = false;
  Twist2 last_;                // last command (base frame), for the decelerating stop
  double last_time_ = 0.0;
  bool have_time_ = false;
};

}  // namespace walkmate
