#pragma once
// Multi-person tracker: one constant-velocity Kalman filter per track (state x, y, vx, vy in the
// map frame), Mahalanobis gating, global nearest neighbour association (Hungarian algorithm over
// the gated costs), and track birth, confirmation and deletion. Tracks coast on their prediction
// through short occlusions and keep their id, which is never reused.
//
// configure() may allocate and throws InputError; everything else is noexcept and allocation-free.
#include <array>
#include <cstdint>
#include <string>

#include "walkmate/core/geometry.hpp"
#include "walkmate/core/status.hpp"
#include "walkmate/follow/detections.hpp"

namespace walkmate {

inline constexpr int kMaxPersonTracks = 24;

struct PersonTrackerConfig {
  /// White-acceleration noise of the constant-velocity model (m/s^2): how briskly people change
  /// pace or direction. 1.0 fits walking; the gate grows with it while a track coasts.
  double accel_std_mps2 = 1.0;
  /// The same for the one track set_steady_track() names: the followed crutch user, who walks
  /// slowly and changes pace gently. A lower value keeps that track's velocity when a passer-by
  /// crossing between it and the robot hides half of it and pulls its measurements aside: with
  /// 1.0 the track turned round with the passer-by and the robot followed a stranger. Only this
  /// track: a low value for every track makes passers-by's tracks lag behind them.
  double steady_accel_std_mps2 = 0.5;
  /// Measurement noise per candidate kind (m, per axis). A single leg is the body's centre only
  /// to within a stride's half-width; a pair or a blob pins it better.
  double leg_pair_std_m = 0.08;
  double single_leg_std_m = 0.15;
  double blob_std_m = 0.10;
  double external_std_m = 0.15;   ///< divided by the observation's confidence
  double initial_speed_std_mps = 1.0;  ///< velocity uncertainty of a new track (per axis)
  /// Gate on the squared Mahalanobis distance; 9.21 keeps 99 % of true matches (chi^2, 2 DOF).
  double gate_chi2 = 9.21;
  /// Hard cap on the distance of a match (m), however uncertain a coasting track has become.
  double gate_max_distance_m = 1.0;
  /// A tentative track needs this many matched frames to be confirmed.
  int confirm_hits = 3;
  /// A tentative track without a match for this long is deleted (s).
  double tentative_timeout_s = 0.6;
  /// A confirmed track coasts without matches for this long before it is deleted (s).
  double confirmed_timeout_s = 2.5;
  /// Added to a tentative track's association cost so that confirmed tracks win close calls.
  double tentative_cost_penalty = 2.0;
  /// No new track is born this close to an existing track's prediction (the other leg of a
  /// person whose legs did not pair, m).
  double birth_separation_m = 0.45;
  /// Velocity estimates are clamped to this speed (m/s): people do not run past a walker.
  double max_speed_mps = 2.5;
};

/// Empty when valid; else "follow.tracker.<key> = value: rule".
std::string check(const PersonTrackerConfig& c);

enum class TrackState : std::uint8_t { tentative = 0, confirmed = 1 };

struct PersonTrack {
  int id = 0;                     ///< unique over the tracker's life, never reused
  TrackState state = TrackState::tentative;
  Vec2 position;                  ///< map frame, at time_s
  Vec2 velocity;                  ///< map frame (m/s)
  /// Covariance of (x, y, vx, vy), row-major.
  std::array<double, 16> covariance{};
  double time_s = 0.0;            ///< time of the estimate (last prediction or update)
  double born_s = 0.0;
  double last_update_s = 0.0;     ///< time of the last matched measurement
  int hits = 0;                   ///< matched measurements so far
  CandidateKind last_kind = CandidateKind::single_leg;

  bool confirmed() const noexcept { return state == TrackState::confirmed; }
  /// Position standard deviation along its worst axis (m).
  double position_std_m() const noexcept;
  /// Constant-velocity extrapolation to time t (no covariance).
  Vec2 position_at(double t) const noexcept { return position + velocity * (t - time_s); }
};

class PersonTracker {
 public:
  void configure(const PersonTrackerConfig& config);
  bool configured() const noexcept { return configured_; }
  const PersonTrackerConfig& config() const noexcept { return config_; }
  /// Forgets every track (ids keep counting up).
  void reset() noexcept { count_ = 0; }

  /// One frame: predicts every track to now, associates the candidates (global nearest
  /// neighbour over the gated costs), updates the matched tracks, starts tentative tracks from
  /// unmatched candidates, confirms and deletes. Returns ok, input_invalid_time when now is not
  /// finite or earlier than the last frame, not_configured before configure().
  Status update(double now, const PersonCandidates& candidates) noexcept;

  /// A measurement of one known track (an external person tracker, e.g. a camera's). Applied
  /// only when it falls in the track's gate. Returns true when applied.
  bool update_track(int id, double stamp, const PersonCandidate& z) noexcept;
  /// Starts a confirmed track at z (the therapist pointing at a person the lasers have not
  /// picked up yet). Returns its id, or 0 when the tracker is full or z is not finite.
  int add_confirmed(double stamp, const PersonCandidate& z) noexcept;
  /// The track predicted with steady_accel_std_mps2 from now on (0: none).
  void set_steady_track(int id) noexcept { steady_id_ = id; }
  int steady_track() const noexcept { return steady_id_; }

  int count() const noexcept { return count_; }
  const PersonTrack& track(int i) const noexcept { return tracks_[static_cast<std::size_t>(i)]; }
  /// The track with this id, or nullptr when it does not exist (any more).
  const PersonTrack* find(int id) const noexcept;
  /// Squared Mahalanobis distance of point p from the track's position (at the track's time).
  static double mahalanobis2(const PersonTrack& t, Vec2 p, double measurement_std_m) noexcept;
  /// The measurement noise the tracker uses for a candidate (m).
  double measurement_std(const PersonCandidate& z) const noexcept;
  double last_time() const noexcept { return last_time_; }

 private:
  void predict(PersonTrack& t, double to) const noexcept;
  void correct(PersonTrack& t, const PersonCandidate& z, double stamp) const noexcept;
  int spawn(double stamp, const PersonCandidate& z, TrackState state) noexcept;
  void solve_assignment(int rows, int cols) noexcept;

  static constexpr int kN = kMaxPersonCandidates > kMaxPersonTracks ? kMaxPersonCandidates : kMaxPersonTracks;
  PersonTrackerConfig config_;
  std::array<PersonTrack, kMaxPersonTracks> tracks_{};
  int count_ = 0;
  int next_id_ = 1;
  int steady_id_ = 0;
  double last_time_ = -1e300;
  bool configured_ = false;
  // Assignment workspace (Hungarian algorithm, 1-based as in its classic form).
  std::array<double, (kN + 1) * (kN + 1)> cost_{};
  std::array<double, kN + 1> u_{}, v_{}, minv_{};
  std::array<int, kN + 1> p_{}, way_{};
  std::array<bool, kN + 1> used_{};
  std::array<int, kN> row_match_{};  // candidate index per track, -1 unmatched
};

}  // namespace walkmate
