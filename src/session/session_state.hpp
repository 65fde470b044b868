#pragma once
// The recorder's running state: aggregates, episode trackers and the preallocated path and
// episode buffers. Copyable, so summary() can close a copy's open episodes without touching
// the live session.
#include <array>
#include <cstddef>
#include <vector>

#include "session/episode.hpp"
#include "walkmate/control/step_io.hpp"
#include "walkmate/intent/intent_estimator.hpp"
#include "walkmate/session/session_config.hpp"
#include "walkmate/session/session_summary.hpp"

namespace walkmate::session {

// Status codes are sparse (-601..6); a slot per code in this window keeps the per-status
// accounting a plain array. A code outside it goes to the last slot ("unknown_status").
inline constexpr int kStatusCodeMin = -700;
inline constexpr std::size_t kStatusSlots = 801;
inline constexpr std::size_t kPushBins = 100;  // 1 N bins; the last one also takes larger pushes

struct SessionState {
  /// Sizes the buffers (allocates) and clears everything.
  void configure(const SessionConfig& c);
  void reset() noexcept;
  void record(const StepInput& in, const StepOutput& out, const intent::IntentOutput* intent) noexcept;
  /// Closes open episodes (a stop still going on, a push, a takeover) at the last cycle and adds
  /// the last position to the path. Never allocates.
  void finish() noexcept;
  SessionSummary to_summary() const;

  SessionConfig config;

  // --- clock ------------------------------------------------------------------------------------
  bool started = false;
  double t_first = 0.0, t_prev = 0.0, t_last_rel = 0.0;
  double session_time = 0.0;
  std::size_t cycles = 0, pauses = 0;

  // --- walking and stops ----------------------------------------------------------------------
  double distance = 0.0, walking_time = 0.0, max_speed = 0.0;
  bool have_pose = false;
  Vec2 pose{}, prev_pose{};
  Pose2 pose_full{};
  bool has_moved = false;    // moved since the start or the last stop
  bool still = true;         // below the moving speed now
  double still_since = 0.0;  // session time the current still period began
  Vec2 still_position{};
  int stops = 0;
  double stopped_time = 0.0, longest_stop = 0.0;
  std::vector<StopEpisode> stop_buf;
  std::size_t stop_n = 0;

  // --- pushes ---------------------------------------------------------------------------------
  Episode push;
  int pushes = 0;
  double pushing_time_episodes = 0.0;
  double w_sum = 0.0, f_mean = 0.0, f_m2 = 0.0, f_max = 0.0;  // weighted Welford over push cycles
  std::array<double, kPushBins> f_hist{};

  // --- takeovers ------------------------------------------------------------------------------
  Episode takeover;
  int takeovers = 0;
  double takeover_time = 0.0;
  double compliance_time = 0.0;  // integral of R_c dt
  std::vector<TakeoverEpisode> takeover_buf;
  std::size_t takeover_n = 0;
  bool takeover_kept = false;  // the open episode has a slot in takeover_buf
  std::size_t dropped = 0;
  double strong_steering_time = 0.0;
  double min_takeover_rc = 1.0;

  // --- statuses and heat ----------------------------------------------------------------------
  std::array<double, kStatusSlots> status_s{};
  std::array<int, kStatusSlots> status_entries{};      // episodes, merged like pushes (merge_gap_s)
  std::array<double, kStatusSlots> status_last_end{};  // end of each status's last cycle
  std::size_t last_slot = kStatusSlots;                // none yet
  std::vector<StatusEpisode> status_buf;               // negative statuses: fault and safety stops
  std::size_t status_ep_n = 0;
  std::array<std::size_t, kStatusSlots> status_ep_of{};  // 1 + index of each status's last episode, 0: none kept
  Episode warning;
  int warnings = 0;
  double warning_time = 0.0, less_load_time = 0.0;
  bool knee_known = false;
  double knee_max = 0.0, knee_t = 0.0;

  // --- clearance ------------------------------------------------------------------------------
  bool clearance_known = false;
  double clearance_min = 0.0, clearance_t = 0.0;
  Vec2 clearance_pos{};

  // --- what was around ------------------------------------------------------------------------
  std::vector<Vec2> footprint;  // config.footprint, or Pepper's shell when that is empty
  ObstacleSighting sighting;  // this cycle's nearest obstacle (the robot's estimate)
  std::vector<Vec2> obstacle_buf;
  std::size_t obstacle_n = 0;
  bool person_known = false;  // follow mode: this cycle's tracked person
  Vec2 person{};
  double person_tracked = 0.0;

  // --- path -----------------------------------------------------------------------------------
  std::vector<PathPoint> path_buf;
  std::size_t path_n = 0;
  double spacing = 0.1, period = 1.0;
  double pending_compliance = 1.0;  // lowest R_c since the last kept point
  double pending_steering = 0.0;    // largest robot share since the last kept point

 private:
  void add_path_point(double t, Vec2 p) noexcept;
  void add_obstacle_point(Vec2 p) noexcept;
  void sight_obstacle(const StepOutput& out) noexcept;
  void record_status(const StepOutput& out, double t0, double t1) noexcept;
  void end_stop(double end) noexcept;
};

std::size_t status_slot(Status s) noexcept;
/// The code a slot stands for (the last slot: none, returns 0 with unknown = true).
int slot_code(std::size_t slot, bool& unknown) noexcept;

}  // namespace walkmate::session
