#pragma once
// Follow mode's perception and target in one object for the controller: leg detection on the
// horizontal lasers, the multi-person tracker, the followed person, and the follow law. One
// step() per control cycle (50 Hz); each laser frame is used once, when its stamp is new.
#include <array>
#include <memory>
#include <string>

#include "walkmate/core/sensor_data.hpp"
#include "walkmate/core/sensor_layout.hpp"
#include "walkmate/core/stamped.hpp"
#include "walkmate/follow/follow_target.hpp"
#include "walkmate/follow/followed_person.hpp"
#include "walkmate/follow/leg_detector.hpp"
#include "walkmate/follow/person_tracker.hpp"
#include "walkmate/follow/proxemic_guard.hpp"

namespace walkmate {

struct FollowerConfig {
  LegDetectorConfig detector;
  PersonTrackerConfig tracker;
  FollowedPersonConfig target;
  FollowConfig follow;
  /// A laser frame older than this is not used (s): two periods of Pepper's 6.66 Hz.
  double laser_timeout_s = 0.3;
  /// An external person observation older than this is not used (s).
  double person_timeout_s = 0.3;
  /// look_behind(): Pepper is blind behind (131-229 deg), where the person stands at the start;
  /// the robot turns this far toward the crutch side so that a side laser sees behind (rad).
  double look_behind_turn_rad = 1.13;  // 65 deg: a person straight behind appears at 115 deg
  /// A leg candidate this close to a mapped obstacle (m, centre to the prior map's nearest
  /// occupied cell) is part of the building: a person's leg is at least a sole's width off a
  /// wall, door frames and furniture legs in the map are on it.
  double map_gap_m = 0.12;
  /// The controller's part of follow mode: a tracked passer-by (a confirmed track other than
  /// the followed person, updated within passer_by_coast_s) counts as an obstacle of this
  /// radius at its predicted position, also where the lasers do not see it (m, s).
  double passer_by_radius_m = 0.25;
  double passer_by_coast_s = 1.5;
  /// The controller's part too: in follow mode R_c(d) falls steepest at this distance (m)
  /// instead of the planner's compliance midpoint M (the study's 1 m, for a person pushing the
  /// robot toward an obstacle). With M = 1 m the base could not move toward anything within
  /// about 0.6 m; beside clutter, with the person on its other side, it stood while the person
  /// walked up to it. The follow law chooses a place 0.35 m clear of the map and the blend's
  /// clearance rule still holds.
  double compliance_midpoint_m = 0.6;
  /// The controller's part too, the approach limit (s; 0: off): along the command's direction
  /// the footprint must have free travel for stop_distance + v T + v^2 / (2 max_accel) in the
  /// local clearance map, else the command is scaled down to the speed that lane allows (its
  /// direction kept). After Nav2's collision monitor "approach" model. The blend weighs only the
  /// nearest obstacle; among clutter and passers-by it drove at walking pace toward the second
  /// nearest, and the contacts came from that.
  double approach_time_s = 1.0;
  /// Inside the stop distance the blend lets the base move only at least this far (rad) off the
  /// nearest obstacle's tangent, away from it (BlendConfig::stop_leave_angle_rad): no sliding
  /// along a passer-by or a wall the base is all but touching.
  double stop_leave_angle_rad = 0.5236;
};

/// Empty when valid; else the first message of the parts' checks.
std::string check(const FollowerConfig& c);

class Follower {
 public:
  /// limits: the controller's motion limits, which the follow law's command keeps to.
  void configure(const SensorLayout& layout, const FollowerConfig& config, const MotionLimits& limits = MotionLimits{});
  /// The footprint the person's distance is measured from, and the prior map the follow law
  /// checks its places in (see FollowTarget::set_geometry). The prior map also screens the leg
  /// candidates: a leg-shaped cluster on a mapped wall (a door frame, a table leg drawn in the
  /// map) is not a person (map_gap_m). Setup side.
  void set_geometry(const Footprint& footprint, std::shared_ptr<const DistanceField> prior);

  /// One control cycle. Runs detection and tracking on every laser frame that is new since the
  /// last step, applies a fresh external observation to the target, updates the target's state
  /// and computes u_h (base frame). Returns the follow law's status (ok, waiting_for_person,
  /// searching_person), or the input fault that made it hold still (u_h zero): not_configured,
  /// input_invalid_time, input_invalid_odometry, input_invalid_laser.
  Status step(double now, const Pose2& map_T_base, const SensorFrame& sensors, const Stamped<PersonObservation>& person,
              Twist2& u_h) noexcept;

  /// The therapist designates a track (its id), or the nearest person behind the robot.
  bool designate(int track_id, double now) noexcept;
  int designate_nearest_behind(const Pose2& map_T_base, double now) noexcept;
  /// Designates the person an external tracker sees (a new confirmed track there). Returns its id, or 0.
  int designate_observed(const Stamped<PersonObservation>& person) noexcept;
  /// The start of a session when nobody is seen behind yet: step() turns the robot in place
  /// (toward the crutch side, look_behind_turn_rad) until a confirmed person stands behind the
  /// pose given here, designates them and starts following (searching_person until then).
  void look_behind(const Pose2& map_T_base) noexcept;
  bool looking_behind() const noexcept { return looking_behind_; }

  /// The proxemic guard (ProxemicGuard) on a base-frame command: every confirmed track updated
  /// within passer_by_coast_s, the followed person's included, is kept proxemic_min_m (plus the
  /// margin) from the footprint. now_velocity: the base's present twist (base frame); wall: the
  /// nearest obstacle's hard limit (base frame), which giving way must not break. The command's
  /// linear part is replaced by the guarded one; its turn is kept.
  ProxemicVerdict guard_people(double now, const Pose2& map_T_base, const Twist2& now_velocity, const KeepOff& wall,
                               Twist2& command) const noexcept;

  /// The follow law's proxemic rule (FollowTarget::proxemics) applied to a base-frame twist:
  /// its linear part loses any component toward the followed person that comes too close.
  Twist2 keep_off_person(const Pose2& map_T_base, const Twist2& u) const noexcept {
    const Vec2 v = law_.proxemics(map_T_base, map_T_base.rotate_vector(u.linear()), target_);
    const Vec2 vb = rotate(v, -map_T_base.yaw);
    return Twist2{vb.x, vb.y, u.omega};
  }

  /// The proxemic rule as a half-plane in the base frame (FollowTarget::proxemic_limit).
  bool proxemic_limit(const Pose2& map_T_base, Vec2& toward_base, double& allowed) const noexcept {
    Vec2 toward_map;
    if (!law_.proxemic_limit(map_T_base, target_, toward_map, allowed)) return false;
    toward_base = rotate(toward_map, -map_T_base.yaw);
    return true;
  }

  const LegDetector& detector() const noexcept { return detector_; }
  const PersonTracker& tracker() const noexcept { return tracker_; }
  const FollowedPerson& target() const noexcept { return target_; }
  const FollowTarget& law() const noexcept { return law_; }
  /// The base's planar motion now (map frame): see FollowTarget::set_travel().
  void set_travel(Vec2 v_map) noexcept { law_.set_travel(v_map); }
  /// The last frame's candidates, after the map screening.
  const PersonCandidates& candidates() const noexcept { return candidates_; }
  /// Candidates dropped because they lay on a mapped obstacle, since configure().
  int dropped_mapped_candidates() const noexcept { return dropped_mapped_; }

 private:
  void use_external(double now, const Stamped<PersonObservation>& person) noexcept;
  /// A passer-by's track, tentative ones included (updated within passer_by_coast_s), that
  /// could meet the base within the proxemic guard's horizon: the follow law's proxemic rule
  /// then leaves the blend room. Tentative tracks count: a crowd member just seen again after
  /// the blind gap between the lasers is as near as a confirmed one.
  bool passer_by_near(double now, const Pose2& map_T_base) const noexcept;
  void drop_mapped_candidates() noexcept;

  FollowerConfig config_;
  LegDetector detector_;
  PersonTracker tracker_;
  FollowedPerson target_;
  FollowTarget law_;
  ProxemicGuard guard_;
  PersonCandidates candidates_;
  std::shared_ptr<const DistanceField> prior_;
  int dropped_mapped_ = 0;
  std::array<double, kMaxLasers> used_stamp_{};
  double used_person_stamp_ = -1e300;
  double last_now_ = -1e300;
  Pose2 behind_of_;            // look_behind(): "behind" is judged in this pose's frame
  bool looking_behind_ = false;
  int laser_count_ = 0;
  bool configured_ = false;
};

}  // namespace walkmate
