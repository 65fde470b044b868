#pragma once
// Parameters of the live map (LiveMap). The height band comes from the SensorLayout, not
// from here: it is a property of the robot's body.
#include <string>

namespace walkmate {

struct PerceptionConfig {
  /// Cell size of the OctoMap and of the projected grid (m).
  double resolution_m = 0.05;
  /// Laser inverse sensor model: P(occupied) at a beam's end / along its free part.
  double prob_hit = 0.7;
  double prob_miss = 0.4;
  /// Sonar model: a weak hit on the echo arc (a 60 deg cone does not say where on the arc the
  /// echo came from) and a weak miss inside the cone.
  double sonar_prob_hit = 0.55;
  double sonar_prob_miss = 0.45;
  /// Infrared spot: binary, so the obstacle's place along the axis is unknown; moderate evidence.
  double infrared_prob_hit = 0.6;
  /// Log-odds clamping (OctoMap's defaults): keeps cells able to change within a few scans.
  double clamp_min = 0.1192;
  double clamp_max = 0.971;
  /// Projection thresholds: P >= occupied_thresh is an obstacle, P <= free_thresh is free,
  /// in between (and never seen) is unknown.
  double occupied_thresh = 0.65;
  double free_thresh = 0.35;
  /// Live evidence decays toward unknown: a cell at clamp_max (or clamp_min) with no new
  /// evidence falls into the unknown band within decay_time_s. 0 disables decay (map building).
  double decay_time_s = 10.0;
  /// Live cells farther than this from the robot in x or y are deleted (memory stays bounded).
  /// 0 disables the rolling bounds (map building from a log).
  double rolling_half_extent_m = 8.0;
  /// Readings of generic scans beyond this are treated as "no return": free space is carved up
  /// to here and nothing is marked (long, grazing returns are the least reliable).
  double max_scan_range_m = 20.0;
};

/// Empty when usable, else "perception.<key> = value: rule".
std::string check(const PerceptionConfig& c);

}  // namespace walkmate
