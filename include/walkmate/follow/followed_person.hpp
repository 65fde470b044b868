#pragma once
// Which track is the person the robot follows. The therapist designates it; it never changes to
// somebody else on its own. When its track is lost the last estimate is kept, and only a track
// that appeared after the loss, alone in a gate around the predicted position, within a time
// limit, re-acquires it. People who were tracked alongside the target are never candidates, and
// a target lost next to another person (a companion walking with it) is not re-acquired from
// new tracks at all: the one who reappears may be either of them.
#include <string>

#include "walkmate/core/geometry.hpp"
#include "walkmate/follow/person_tracker.hpp"

namespace walkmate {

struct FollowedPersonConfig {
  /// The target counts as lost when its track had no measurement for this long (s). The
  /// tracker keeps coasting longer; following a pure prediction for long is not safe.
  double lost_after_s = 1.0;
  /// Re-acquisition gate around the predicted position: radius = base + growth * time lost,
  /// capped (m, m/s, m). The prediction runs the last velocity for at most predict_horizon_s.
  double reacquire_radius_m = 0.5;
  double reacquire_growth_mps = 0.5;
  double reacquire_radius_max_m = 1.5;
  double predict_horizon_s = 1.0;
  /// After this long lost, the target is given up and must be designated again (s).
  double reacquire_timeout_s = 15.0;
  /// Lost next to somebody else (another confirmed track this close to the target when it was
  /// lost, m): who comes out of the crowd cannot be told apart with lasers alone, so only the
  /// target's own track, an external tracker or the therapist re-acquires it.
  double ambiguity_radius_m = 1.0;
  /// designate_nearest_behind() looks this far (m).
  double designate_max_distance_m = 3.0;
};

/// Empty when valid; else "follow.target.<key> = value: rule".
std::string check(const FollowedPersonConfig& c);

enum class TargetState : unsigned char {
  none = 0,      ///< nobody designated (or given up): the therapist must designate
  tracking = 1,  ///< the target's track is being updated
  lost = 2,      ///< no measurement for lost_after_s: last estimate kept, re-acquisition open
};
const char* to_string(TargetState s) noexcept;

/// The target's estimate as the follow law uses it.
struct TargetEstimate {
  Vec2 position;       ///< map frame (predicted to the query time when tracking)
  Vec2 velocity;       ///< map frame, m/s
  double time_s = 0.0; ///< time of the last measurement
};

class FollowedPerson {
 public:
  void configure(const FollowedPersonConfig& config);
  const FollowedPersonConfig& config() const noexcept { return config_; }

  /// The therapist points at a track. False (nothing changes) when it does not exist.
  bool designate(const PersonTracker& tracker, int track_id, double now) noexcept;
  /// The nearest confirmed track behind the robot (x < 0 in the base frame) within
  /// designate_max_distance_m. Returns its id, or 0 (nothing changes) when there is none.
  int designate_nearest_behind(const PersonTracker& tracker, const Pose2& map_T_base, double now) noexcept;
  void release() noexcept { state_ = TargetState::none; id_ = 0; }

  /// Once per frame after the tracker's update. Returns the state.
  TargetState update(const PersonTracker& tracker, double now) noexcept;

  /// Re-acquisition gate at now while lost: a point inside it is consistent with the target.
  bool in_reacquire_gate(Vec2 p, double now) const noexcept;
  /// Binds the target to another track (used for an external observation turned into a new
  /// track while lost). The caller has checked in_reacquire_gate(). The estimate follows at
  /// the next update().
  void rebind(int track_id) noexcept;

  TargetState state() const noexcept { return state_; }
  int track_id() const noexcept { return id_; }
  /// The last estimate: the live track while tracking, the kept one while lost.
  const TargetEstimate& estimate() const noexcept { return estimate_; }
  /// Position predicted to now (the last velocity for at most predict_horizon_s).
  Vec2 predicted_position(double now) const noexcept;
  double lost_since() const noexcept { return lost_since_; }
  /// True while lost next to somebody else (see ambiguity_radius_m).
  bool lost_ambiguous() const noexcept { return state_ == TargetState::lost && ambiguous_; }
  int reacquisitions() const noexcept { return reacquisitions_; }

 private:
  void take(const PersonTrack& t, double now) noexcept;

  FollowedPersonConfig config_;
  TargetState state_ = TargetState::none;
  int id_ = 0;
  TargetEstimate estimate_;
  double lost_since_ = 0.0;
  bool ambiguous_ = false;
  int reacquisitions_ = 0;
};

}  // namespace walkmate
