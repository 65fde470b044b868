#pragma once
// The benchmark's figures for one run (spec/scenarios.md "Results"), computed from the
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

struct FollowMetrics {
  double min_distance_m = 0.0;
  double mean_distance_m = 0.0;
  double in_band_fraction = 0.0;
  double band_min_m = 0.0, band_max_m = 0.0;  ///< extension: the band used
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
  double intent_direction_error_deg = 0.0;     ///< mean angle between the controller's intent and the person's wish
  double mean_compliance = 1.0;                ///< mean R_c over cycles where the person wants to move
  double min_compliance = 1.0;
  double max_knee_temperature_c = 0.0;
  double tremor_hz = 0.0;
  int steps = 0;
  std::vector<std::pair<std::string, int>> statuses;  ///< controller status -> cycles, by first appearance
};

/// Figures of one run. band: the follow band (footprint to person, m).
RunMetrics compute_metrics(const Scenario& s, const sim::RunLog& log, const sim::SimConfig& config);

/// The expect block's checks that failed (empty: met, or nothing expected), one line each, e.g.
/// "collisions = 2, expected 0".
std::vector<std::string> check_expect(const Scenario& s, const RunMetrics& m);

/// The p-th percentile (0..100) of values by linear interpolation; 0 for none. Sorts a copy.
double percentile(std::vector<double> values, double p);

}  // namespace walkmate::bench
