#include "walkmate/perception/perception_config.hpp"

#include <cmath>
#include <sstream>

namespace walkmate {

namespace {
std::string bad(const char* key, double value, const char* rule) {
  std::ostringstream s;
  s << "perception." << key << " = " << value << ": " << rule;
  return s.str();
}
bool in_open(double v, double lo, double hi) { return std::isfinite(v) && v > lo && v < hi; }
}  // namespace

std::string check(const PerceptionConfig& c) {
  if (!(std::isfinite(c.resolution_m) && c.resolution_m >= 0.01 && c.resolution_m <= 1.0)) {
    return bad("resolution", c.resolution_m, "must be in [0.01, 1] m");
  }
  if (!in_open(c.prob_hit, 0.5, 1.0)) return bad("prob_hit", c.prob_hit, "must be in (0.5, 1)");
  if (!in_open(c.prob_miss, 0.0, 0.5)) return bad("prob_miss", c.prob_miss, "must be in (0, 0.5)");
  if (!in_open(c.sonar_prob_hit, 0.5, 1.0)) return bad("sonar_prob_hit", c.sonar_prob_hit, "must be in (0.5, 1)");
  if (!in_open(c.sonar_prob_miss, 0.0, 0.5)) return bad("sonar_prob_miss", c.sonar_prob_miss, "must be in (0, 0.5)");
  if (!in_open(c.infrared_prob_hit, 0.5, 1.0)) {
    return bad("infrared_prob_hit", c.infrared_prob_hit, "must be in (0.5, 1)");
  }
  // The projection thresholds must be reachable inside the clamping range, or cells could never
  // become free/occupied.
  if (!in_open(c.clamp_min, 0.0, 0.5)) return bad("clamp_min", c.clamp_min, "must be in (0, 0.5)");
  if (!in_open(c.free_thresh, c.clamp_min, 0.5)) return bad("free_thresh", c.free_thresh, "must be in (clamp_min, 0.5)");
  if (!in_open(c.clamp_max, 0.5, 1.0)) return bad("clamp_max", c.clamp_max, "must be in (0.5, 1)");
  if (!in_open(c.occupied_thresh, 0.5, c.clamp_max)) {
    return bad("occupied_thresh", c.occupied_thresh, "must be in (0.5, clamp_max)");
  }
  if (!(std::isfinite(c.decay_time_s) && c.decay_time_s >= 0.0)) {
    return bad("decay_time", c.decay_time_s, "must be >= 0 s (0 disables decay)");
  }
  if (!(std::isfinite(c.rolling_half_extent_m) && c.rolling_half_extent_m >= 0.0)) {
    return bad("rolling_half_extent", c.rolling_half_extent_m, "must be >= 0 m (0 disables the rolling bounds)");
  }
  if (!(std::isfinite(c.max_scan_range_m) && c.max_scan_range_m > 0.0 && c.max_scan_range_m <= 100.0)) {
    return bad("max_scan_range", c.max_scan_range_m, "must be in (0, 100] m");
  }
  return {};
}

}  // namespace walkmate
