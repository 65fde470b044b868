// SessionState -> SessionSummary: the derived figures (means, spread, percentiles, per-status
// tables) computed once after the session instead of every cycle.
#include "walkmate/session/session_summary.hpp"

#include <algorithm>
#include <cmath>

#include "session/session_state.hpp"

namespace walkmate::session {

const char* to_string(TakeoverReason r) noexcept {
  switch (r) {
    case TakeoverReason::low_compliance:
      return "low_compliance";
    case TakeoverReason::deviation:
      return "deviation";
    case TakeoverReason::safety_status:
      return "safety_status";
  }
  return "unknown";
}

namespace {

// The q-quantile of a time-weighted histogram of 1 N bins, linear within the bin.
double hist_quantile(const std::array<double, kPushBins>& h, double total, double q) {
  if (total <= 0.0) return 0.0;
  const double target = q * total;
  double acc = 0.0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    if (h[i] > 0.0 && acc + h[i] >= target) return static_cast<double>(i) + (target - acc) / h[i];
    acc += h[i];
  }
  return static_cast<double>(h.size());
}

}  // namespace

SessionSummary SessionState::to_summary() const {
  SessionSummary s;
  s.session_time_s = session_time;
  s.walking_time_s = walking_time;
  s.distance_m = distance;
  s.mean_walking_speed_mps = walking_time > 0.0 ? distance / walking_time : 0.0;
  s.max_speed_mps = max_speed;
  s.stops = stops;
  s.stopped_time_s = stopped_time;
  s.mean_stop_s = stops > 0 ? stopped_time / stops : 0.0;
  s.longest_stop_s = longest_stop;

  s.pushes = pushes;
  s.pushing_time_s = pushing_time_episodes;
  s.mean_push_s = pushes > 0 ? pushing_time_episodes / pushes : 0.0;
  s.mean_push_force_n = w_sum > 0.0 ? f_mean : 0.0;
  s.push_force_std_n = w_sum > 0.0 ? std::sqrt(std::max(0.0, f_m2 / w_sum)) : 0.0;
  s.max_push_force_n = f_max;
  s.push_force_p50_n = std::min(f_max, hist_quantile(f_hist, w_sum, 0.5));
  s.push_force_p90_n = std::min(f_max, hist_quantile(f_hist, w_sum, 0.9));

  s.takeovers = takeovers;
  s.takeover_time_s = takeover_time;
  s.mean_compliance = session_time > 0.0 ? compliance_time / session_time : 1.0;
  s.strong_steering_time_s = strong_steering_time;
  s.min_takeover_compliance = min_takeover_rc;
  s.status_episodes.assign(status_buf.begin(), status_buf.begin() + static_cast<std::ptrdiff_t>(status_ep_n));
  s.obstacles_near.assign(obstacle_buf.begin(), obstacle_buf.begin() + static_cast<std::ptrdiff_t>(obstacle_n));
  s.person_tracked_s = person_tracked;
  s.takeover_episodes.assign(takeover_buf.begin(), takeover_buf.begin() + static_cast<std::ptrdiff_t>(takeover_n));
  s.stop_episodes.assign(stop_buf.begin(), stop_buf.begin() + static_cast<std::ptrdiff_t>(stop_n));

  // Normal statuses first (0, 1, ...), then faults from -1xx down, as a reader scans them.
  std::vector<std::size_t> seen;
  for (std::size_t i = 0; i < kStatusSlots; ++i) {
    if (status_entries[i] > 0) seen.push_back(i);
  }
  std::stable_sort(seen.begin(), seen.end(), [](std::size_t a, std::size_t b) {
    bool ua = false, ub = false;
    const int ca = slot_code(a, ua), cb = slot_code(b, ub);
    if (ua != ub) return ub;
    if ((ca >= 0) != (cb >= 0)) return ca >= 0;
    return ca >= 0 ? ca < cb : ca > cb;
  });
  for (std::size_t i : seen) {
    bool unknown = false;
    const int code = slot_code(i, unknown);
    StatusTime st{unknown ? "unknown_status" : to_string(static_cast<Status>(code)), code, status_s[i],
                  status_entries[i]};
    s.statuses.push_back(st);
    if (unknown || code >= 0) continue;
    if (stage_of(static_cast<Status>(code)) == 2) {
      s.safety_stops.push_back(st);
    } else {
      s.fault_stops.push_back(st);
    }
  }
  const std::size_t ts = status_slot(Status::thermal_stop), lim = status_slot(Status::limited);
  s.thermal_stops = status_entries[ts];
  s.thermal_stop_s = status_s[ts];
  s.thermal_limited = status_entries[lim];
  s.thermal_limited_s = status_s[lim];
  s.thermal_warnings = warnings;
  s.thermal_warning_s = warning_time;
  s.ask_less_load_s = less_load_time;
  s.knee_temperature_known = knee_known;
  s.max_knee_temperature_c = knee_max;
  s.max_knee_temperature_t_s = knee_t;

  s.clearance_known = clearance_known;
  s.min_clearance_m = clearance_min;
  s.min_clearance_t_s = clearance_t;
  s.min_clearance_position = clearance_pos;

  s.path.assign(path_buf.begin(), path_buf.begin() + static_cast<std::ptrdiff_t>(path_n));
  s.path_spacing_m = spacing;
  s.cycles = cycles;
  s.pauses = pauses;
  s.dropped_episodes = dropped;
  return s;
}

}  // namespace walkmate::session
