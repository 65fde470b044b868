#pragma once
// Follow mode's proxemic guard: the robot gets out of people's way. Every tracked person who
// walks at the robot (the followed one and passers-by alike) must stay at least their minimum
// distance (FollowConfig::proxemic_min_m, for the followed person the band's inner edge) from
// the footprint (to their centre) over the next proxemic_horizon_s, assuming they keep their
// pace;
// people never give way to the robot (a person turning back, a passer-by walking straight on),
// so the robot takes the whole avoidance on itself.
//
// Each person gives one half-plane of admissible base velocities (optimal reciprocal collision
// avoidance, ORCA, after van den Berg et al. 2011, with all the responsibility on the robot); the
// guarded velocity is the admissible one nearest the wanted velocity within the speed limit, so
// the follow law's motion is kept where it is safe and yielding means sliding aside or backing
// off. Where no velocity keeps everyone out (cornered), the one that violates the worst
// half-plane least is taken.
//
// Allocation-free and noexcept: a fixed array of half-planes, a 2-D incremental linear program.
#include "walkmate/core/geometry.hpp"
#include "walkmate/follow/person_tracker.hpp"

namespace walkmate {

/// A person the guard keeps away from (map frame).
struct GuardedPerson {
  Vec2 position;
  Vec2 velocity;
  /// From the base origin toward the person, the footprint's extent (m): the person's distance
  /// to the base origin less their distance to the footprint.
  double footprint_reach_m = 0.0;
  /// Kept at least this far from the footprint to the centre (m), plus the guard's margin.
  double min_distance_m = 0.5;
  /// Given way to only while walking at the robot at least this fast (m/s, toward the base).
  double approach_min_mps = 0.0;
};

enum class ProxemicVerdict : unsigned char {
  clear = 0,       ///< nobody is in the way: the wanted velocity is kept
  giving_way = 1,  ///< the velocity was changed to keep a person at the proxemic minimum
  cornered = 2,    ///< no velocity keeps everyone out: the least violating one is taken
};
const char* to_string(ProxemicVerdict v) noexcept;

/// A half-plane of velocities (map frame): the component along `toward` (unit) at most allowed_mps.
struct KeepOff {
  Vec2 toward;
  double allowed_mps = 0.0;
};

struct ProxemicGuardSettings {
  double min_distance_m = 0.5;  ///< footprint to a person's centre (FollowConfig::proxemic_min_m)
  double margin_m = 0.1;        ///< added for the tracker's error (FollowConfig::proxemic_margin_m)
  double horizon_s = 2.0;       ///< how far ahead a meeting counts (FollowConfig::proxemic_horizon_s)
  double max_speed_mps = 0.35;  ///< the base's speed limit
};

/// Whether a person `gap_m` beyond their kept distance (footprint to their centre, less the
/// minimum and the margin) walking at `speed_mps` could meet the base within the horizon, both
/// at full speed: the guard leaves out anyone further.
inline bool could_meet_within_horizon(double gap_m, double speed_mps, const ProxemicGuardSettings& s) noexcept {
  return gap_m <= s.horizon_s * (s.max_speed_mps + speed_mps);
}

class ProxemicGuard {
 public:
  static constexpr int kMaxPeople = kMaxPersonTracks;

  void configure(const ProxemicGuardSettings& s) noexcept { settings_ = s; }
  const ProxemicGuardSettings& settings() const noexcept { return settings_; }

  /// The velocity (map frame) nearest `wanted` that keeps every one of `people` (at most
  /// kMaxPeople are used) out of the proxemic minimum over the horizon, given the base's
  /// present velocity `now_velocity` (map frame) and position `base`. Writes it to `guarded`.
  /// `wall` is a hard limit besides (the nearest obstacle the base must not run into while it
  /// gives way): the velocity's component along wall.toward is at most wall.allowed_mps, also
  /// when cornered (the people's half-planes give way first). wall.toward zero: none.
  ProxemicVerdict guard(Vec2 base, Vec2 now_velocity, Vec2 wanted, const GuardedPerson* people, int count,
                        const KeepOff& wall, Vec2& guarded) const noexcept;

 private:
  ProxemicGuardSettings settings_;
};

}  // namespace walkmate
