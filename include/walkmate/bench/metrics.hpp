#pragma once
// The benchmark's figures for one run (docs/scenarios.md "Results"), computed from the
// simulator's log, i.e. from ground truth, never from the robot's own estimates.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "walkmate/scenario/scenario.hpp"
#include "walkmate/sim/simulation.hpp"

namespace walkmate::bench {

struct Percentiles {
  double p50 = 0.0, p99 = 0.0, max = 0.0;
};

/// How well the controller tracked the person it follows (StepRecord::person_estimate against
/// the simulator's person), from the first cycle with someone designated.
struct TrackingMetrics {
  double tracking_fraction = 0.0;      ///< of the cycles after designation, with the track updated
  double mean_error_m = 0.0;           ///< estimate to the true person, while tracking
  double p95_error_m = 0.0;
  int id_switches = 0;                 ///< the followed track id changed (re-acquisitions included)
  double id_switches_per_min = 0.0;
  double wrong_person_fraction = 0.0;  ///< of the tracking cycles, the estimate > kWrongPersonM off
  int losses = 0;                      ///< tracking -> lost or nobody
  /// Farther than this from the true person, the estimate is taken to be on someone else: more
  /// than a person's width, well beyond the tracker's error on the person (0.05-0.1 m).
  static constexpr double kWrongPersonM = 0.6;
};

struct FollowMetrics {
  double min_distance_m = 0.0;
  double mean_distance_m = 0.0;
  double in_band_fraction = 0.0;
  double band_min_m = 0.0, band_max_m = 0.0;  ///< extension: the band used
  /// Extension: footprint to the nearest passer-by's centre over the run (m; 1e9: nobody).
  double min_passer_by_distance_m = 1e9;
  TrackingMetrics tracking;                   ///< extension
};

struct RunMetrics {
  bool success = false;
  bool reached_goal = false;
  int collisions = 0;
  double min_clearance_m = 0.0;
  double time_s = 0.0;
  double path_length_m = 0.0;
  double max_speed_mps = 0.0;
  double max_accel_mps2 = 0.0;
  double agreement = 0.0;
  Percentiles cycle_us;
  std::optional<FollowMetrics> follow;
  // --- extensions ---------------------------------------------------------------------------
  std::vector<std::string> collided_with;      ///< per contact episode: map | box | cylinder | moving | person
  /// Mean angle between the intent's planar velocity (map frame) and where the person wants to
  /// go. It includes the patient mapping and the steering, not only the estimate: with east/west
  /// mapped to turning, a sideways push is a turn whose linear part points along the base, so a
  /// correct estimate shows the heading error until the turn is done.
  double intent_direction_error_deg = 0.0;
  /// Mean angle between the estimated push and the true push (both base frame) over the cycles
  /// where the estimator acted on a push: the estimator's own direction error.
  double push_direction_error_deg = 0.0;
  double mean_compliance = 1.0;                ///< mean R_c over cycles where the person wants to move
  double min_compliance = 1.0;
  double max_knee_temperature_c = 0.0;
  double tremor_hz = 0.0;
  int steps = 0;
  std::vector<std::pair<std::string, int>> statuses;  ///< controller status -> cycles, by first appearance
};

/// Figures of one run. band: the follow band (footprint to person, m).
RunMetrics compute_metrics(const Scenario& s, const sim::RunLog& log, const sim::SimConfig& config);

/// The tracking figures of a follow run (all zero when nobody was ever designated).
TrackingMetrics compute_tracking(const sim::RunLog& log);

/// The expect block's checks that failed (empty: met, or nothing expected), one line each, e.g.
/// "collisions = 2, expected 0".
std::vector<std::string> check_expect(const Scenario& s, const RunMetrics& m);

/// The p-th percentile (0..100) of values by linear interpolation; 0 for none. Sorts a copy.
double percentile(std::vector<double> values, double p);

}  // namespace walkmate::bench
