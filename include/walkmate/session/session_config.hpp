#pragma once
// What counts as walking, a stop, a push and a takeover in a therapist's session summary, and
// how much the recorder keeps. The defaults follow the study's trial (0.35 m/s limit, 50 Hz).
#include <cstddef>
#include <string>
#include <vector>

#include "walkmate/core/geometry.hpp"

namespace walkmate::session {

/// Pepper's shell, the same polygon the clearance module measures from.
std::vector<Vec2> default_footprint();

struct SessionConfig {
  // --- walking and stops ----------------------------------------------------------------------
  /// Measured base speed (m/s, odometry) above which the robot (and the person) is walking.
  /// Well below the trial's 0.35 m/s, above odometry jitter while standing.
  double moving_speed_mps = 0.05;
  /// A stop is a moving -> still transition that stays still at least this long (s); shorter
  /// dips (a hesitation, a ramp through zero) are part of the walk.
  double min_stop_s = 1.0;
  /// A cycle gap longer than this (s) is a pause of the recording, not session time.
  double max_gap_s = 0.5;

  // --- pushes (the study's future work: a quantitative analysis of push pressure) ------------
  /// A push episode starts when the intent confidence reaches this (0..1) ...
  double push_confidence = 0.5;
  /// ... or the estimated push force reaches this (N).
  double push_force_n = 5.0;
  /// Episodes of pushes and takeovers separated by less than this (s) are one episode, so a
  /// flickering detector does not inflate the counts.
  double merge_gap_s = 0.3;

  // --- takeovers ------------------------------------------------------------------------------
  /// The robot took over while R_c is below this (docs/method.md eq. 5: 0.5 at d = 1 m) and the
  /// person's intent moves toward the nearest obstacle faster than takeover_toward_mps: R_c
  /// only limits the component toward the obstacle (docs/method.md section 2), so walking along a
  /// corridor wall with a low R_c is not a takeover ...
  double takeover_compliance = 0.5;
  double takeover_toward_mps = 0.05;
  /// ... or the command's linear velocity differs from the person's intent by more than this
  /// (m/s) while an obstacle or stop constraint shaped it (speed/acceleration limits and the
  /// backward/lateral settings are the therapist's choices, not a takeover) ...
  double takeover_deviation_mps = 0.1;
  /// ... or the turn rate differs by more than this (rad/s) under the same rule. Safety statuses
  /// (-2xx) are always a takeover.
  double takeover_deviation_radps = 0.3;

  // --- what is kept (all preallocated in configure()) -----------------------------------------
  /// The path keeps a point per path_spacing_m of travel or per path_period_s, whichever first.
  double path_spacing_m = 0.1;
  double path_period_s = 1.0;
  /// Path points kept. Default: 2 hours at Pepper's 0.55 m/s cap (5.5 + 1 points/s). When full,
  /// every second point is dropped and the spacing doubles, so a longer session still fits.
  std::size_t path_capacity = 47000;
  /// Takeover, stop and fault/safety episodes whose places are kept (all are counted).
  std::size_t episode_capacity = 1000;

  // --- what was around (the picture's obstacles) ------------------------------------------------
  /// The nearest obstacle is kept with the path while the footprint's clearance is below this
  /// (m): 1 m is where R_c is 0.5 (docs/method.md eq. 5) ...
  double obstacle_near_m = 1.0;
  /// ... up to this many points (thinned to every second one when full).
  std::size_t obstacle_capacity = 20000;
  /// The robot's footprint (base frame, convex, counter-clockwise): the obstacle lies at the
  /// reported clearance beyond the footprint's edge. Empty (the default): default_footprint().
  std::vector<Vec2> footprint;

  // --- the words -------------------------------------------------------------------------------
  /// The summary's language (ISO 639-1). "en" by default; a language needs a strings table
  /// (`src/session/strings_<code>.cpp`).
  std::string language = "en";

  /// Empty string when valid, else "session.<key> = <value>: <rule>".
  std::string check() const;
};

}  // namespace walkmate::session
