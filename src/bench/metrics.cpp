#include "walkmate/bench/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace walkmate::bench {

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double pos = std::clamp(p, 0.0, 100.0) / 100.0 * static_cast<double>(values.size() - 1);
  const std::size_t i = static_cast<std::size_t>(std::floor(pos));
  const std::size_t j = std::min(i + 1, values.size() - 1);
  const double f = pos - static_cast<double>(i);
  return values[i] * (1.0 - f) + values[j] * f;
}

namespace {
double angle_between_deg(Vec2 a, Vec2 b) {
  const double c = std::clamp(dot(a, b) / (norm(a) * norm(b)), -1.0, 1.0);
  return std::acos(c) * 180.0 / kPi;
}
}  // namespace

RunMetrics compute_metrics(const Scenario& s, const sim::RunLog& log, const sim::SimConfig& config) {
  RunMetrics m;
  m.reached_goal = log.reached_goal;
  m.collisions = log.collisions;
  for (sim::TruthKind k : log.collision_kinds) m.collided_with.emplace_back(sim::to_string(k));
  m.time_s = log.end_time;
  m.tremor_hz = log.tremor_hz;
  m.steps = static_cast<int>(log.steps.size());
  m.min_clearance_m = sim::World::kMaxQueryDistance;
  std::vector<double> cycle;
  cycle.reserve(log.steps.size());
  double agree_sum = 0.0, intent_err_sum = 0.0, push_err_sum = 0.0, rc_sum = 0.0;
  int agree_n = 0, intent_n = 0, push_n = 0;
  double follow_sum = 0.0;
  int in_band = 0;
  const bool follow = s.mode == ControlMode::follow;
  FollowMetrics fm;
  fm.min_distance_m = 1e9;
  fm.band_min_m = config.follow_band_min_m;
  fm.band_max_m = config.follow_band_max_m;
  for (std::size_t i = 0; i < log.steps.size(); ++i) {
    const sim::StepRecord& r = log.steps[i];
    cycle.push_back(r.step_us);
    {
      const std::string st = to_string(r.status);
      auto it = std::find_if(m.statuses.begin(), m.statuses.end(), [&](const auto& e) { return e.first == st; });
      if (it == m.statuses.end()) {
        m.statuses.emplace_back(st, 1);
      } else {
        ++it->second;
      }
    }
    m.min_clearance_m = std::min(m.min_clearance_m, r.clearance);
    m.max_speed_mps = std::max(m.max_speed_mps, r.velocity.speed());
    m.max_knee_temperature_c = std::max(m.max_knee_temperature_c, r.knee_temperature);
    if (i > 0) {
      const sim::StepRecord& q = log.steps[i - 1];
      m.path_length_m += norm(r.pose.position() - q.pose.position());
      // Acceleration of the base's planar velocity in its own frame: what the limit bounds.
      const double a = norm(r.velocity.linear() - q.velocity.linear()) / (r.t - q.t);
      m.max_accel_mps2 = std::max(m.max_accel_mps2, a);
    }
    const double w = norm(r.wanted_velocity);
    if (w > config.wants_to_move_mps) {
      const double v = norm(r.velocity_map);
      agree_sum += v > 1e-3 ? dot(r.wanted_velocity, r.velocity_map) / (w * v) : 0.0;
      ++agree_n;
      rc_sum += r.compliance;
      m.min_compliance = std::min(m.min_compliance, r.compliance);
      const Vec2 intent_map = r.pose.rotate_vector(r.intent.linear());
      if (norm(intent_map) > 1e-3) {
        intent_err_sum += angle_between_deg(intent_map, r.wanted_velocity);
        ++intent_n;
      }
    }
    if (!r.intent.is_zero() && norm(r.push_force) > 0.0 && norm(r.push_estimate) > 0.0) {
      push_err_sum += angle_between_deg(r.push_estimate, r.push_force);
      ++push_n;
    }
    if (follow) {
      fm.min_distance_m = std::min(fm.min_distance_m, r.person_distance);
      fm.min_passer_by_distance_m = std::min(fm.min_passer_by_distance_m, r.passer_by_distance);
      follow_sum += r.person_distance;
      if (r.person_distance >= config.follow_band_min_m && r.person_distance <= config.follow_band_max_m) ++in_band;
    }
  }
  if (log.steps.empty()) m.min_clearance_m = 0.0;
  m.agreement = agree_n > 0 ? agree_sum / agree_n : 0.0;
  m.mean_compliance = agree_n > 0 ? rc_sum / agree_n : 1.0;
  m.intent_direction_error_deg = intent_n > 0 ? intent_err_sum / intent_n : 0.0;
  m.push_direction_error_deg = push_n > 0 ? push_err_sum / push_n : 0.0;
  m.cycle_us = {percentile(cycle, 50.0), percentile(cycle, 99.0), cycle.empty() ? 0.0 : *std::max_element(cycle.begin(), cycle.end())};
  if (follow) {
    const double n = static_cast<double>(std::max<std::size_t>(log.steps.size(), 1));
    fm.mean_distance_m = follow_sum / n;
    fm.in_band_fraction = in_band / n;
    if (log.steps.empty()) fm.min_distance_m = 0.0;
    fm.tracking = compute_tracking(log);
    m.follow = fm;
    const double last = log.steps.empty() ? -1.0 : log.steps.back().person_distance;
    const bool in_band_at_end = last >= config.follow_band_min_m && last <= config.follow_band_max_m;
    m.success = log.person_finished && m.collisions == 0 && in_band_at_end;
  } else {
    m.success = m.reached_goal && m.collisions == 0;
  }
  return m;
}

TrackingMetrics compute_tracking(const sim::RunLog& log) {
  TrackingMetrics f;
  std::vector<double> errors;
  errors.reserve(log.steps.size());
  int designated = 0, wrong = 0, last_id = 0;
  bool was_tracking = false;
  double first_t = -1.0, last_t = 0.0;
  for (const sim::StepRecord& r : log.steps) {
    const FollowedPersonOutput& e = r.person_estimate;
    if (e.track_id != 0 && first_t < 0.0) first_t = r.t;
    if (first_t < 0.0) continue;
    ++designated;
    last_t = r.t;
    if (e.tracking) {
      const double err = norm(e.position - r.person);
      errors.push_back(err);
      if (err > TrackingMetrics::kWrongPersonM) ++wrong;
    }
    if (was_tracking && !e.tracking) ++f.losses;
    if (e.track_id != 0 && last_id != 0 && e.track_id != last_id) ++f.id_switches;
    if (e.track_id != 0) last_id = e.track_id;
    was_tracking = e.tracking;
  }
  if (designated == 0) return f;
  f.tracking_fraction = static_cast<double>(errors.size()) / designated;
  if (!errors.empty()) {
    double sum = 0.0;
    for (double x : errors) sum += x;
    f.mean_error_m = sum / static_cast<double>(errors.size());
    f.p95_error_m = percentile(errors, 95.0);
    f.wrong_person_fraction = static_cast<double>(wrong) / static_cast<double>(errors.size());
  }
  const double minutes = (last_t - first_t) / 60.0;
  f.id_switches_per_min = minutes > 1e-9 ? f.id_switches / minutes : 0.0;
  return f;
}

std::vector<std::string> check_expect(const Scenario& s, const RunMetrics& m) {
  std::vector<std::string> out;
  const ExpectSpec& e = s.expect;
  auto fail = [&](const std::string& what) { out.push_back(what); };
  std::ostringstream o;
  if (e.success && *e.success != m.success) {
    fail(std::string("success = ") + (m.success ? "true" : "false") + ", expected " + (*e.success ? "true" : "false"));
  }
  if (e.collisions && *e.collisions != m.collisions) {
    fail("collisions = " + std::to_string(m.collisions) + ", expected " + std::to_string(*e.collisions));
  }
  if (e.min_clearance_m && m.min_clearance_m < *e.min_clearance_m) {
    fail("min_clearance_m = " + std::to_string(m.min_clearance_m) + ", expected at least " + std::to_string(*e.min_clearance_m));
  }
  if (e.min_agreement && m.agreement < *e.min_agreement) {
    fail("agreement = " + std::to_string(m.agreement) + ", expected at least " + std::to_string(*e.min_agreement));
  }
  if (e.max_time_s && (!m.reached_goal || m.time_s > *e.max_time_s)) {
    fail("time_s = " + std::to_string(m.time_s) + (m.reached_goal ? "" : " (goal not reached)") + ", expected at most " +
         std::to_string(*e.max_time_s));
  }
  return out;
}

}  // namespace walkmate::bench
