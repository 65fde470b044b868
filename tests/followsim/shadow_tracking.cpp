#include "followsim/shadow_tracking.hpp"

#include <algorithm>
#include <cmath>

#include "walkmate/bench/metrics.hpp"

namespace walkmate::followsim {

ShadowFollower::ShadowFollower(std::unique_ptr<Controller> inner, const Scenario& s, const SensorLayout& layout)
    : inner_(std::move(inner)) {
  config_.follow.max_speed_mps = s.limits.max_speed;  // as bench::baseline_config()
  follower_.configure(layout, config_);
  samples_.reserve(static_cast<std::size_t>(s.duration / 0.02) + 2);
}

Status ShadowFollower::step(const StepInput& in, StepOutput& out) noexcept {
  const Status st = inner_->step(in, out);
  if (follower_.target().state() == TargetState::none && in.person.fresh(in.now, config_.person_timeout_s)) {
    follower_.designate_observed(in.person);
  }
  Twist2 u;
  follower_.step(in.now, in.map_T_base.value, in.sensors, in.person, u);
  const FollowedPerson& target = follower_.target();
  samples_.push_back({in.now, target.state(), target.track_id(), target.predicted_position(in.now)});
  return st;
}

TrackingFigures tracking_figures(const std::vector<ShadowSample>& shadow, const sim::RunLog& log) {
  TrackingFigures f;
  const std::size_t n = std::min(shadow.size(), log.steps.size());
  std::vector<double> errors;
  int designated = 0, tracking = 0, wrong = 0;
  int last_id = 0;
  TargetState last_state = TargetState::none;
  double first_t = -1.0, last_t = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const ShadowSample& s = shadow[i];
    const sim::StepRecord& r = log.steps[i];
    if (s.state != TargetState::none && first_t < 0.0) first_t = s.t;
    if (first_t >= 0.0) ++designated;
    if (s.state == TargetState::tracking) {
      ++tracking;
      const double e = norm(s.estimate - r.person);
      errors.push_back(e);
      if (e > 0.6) ++wrong;
    }
    if (last_state == TargetState::tracking && s.state != TargetState::tracking) ++f.losses;
    if (s.track_id != 0 && last_id != 0 && s.track_id != last_id) ++f.id_switches;
    if (s.track_id != 0) last_id = s.track_id;
    last_state = s.state;
    last_t = s.t;
  }
  f.tracking_fraction = designated > 0 ? static_cast<double>(tracking) / designated : 0.0;
  if (!errors.empty()) {
    double sum = 0.0;
    for (double e : errors) sum += e;
    f.mean_error_m = sum / static_cast<double>(errors.size());
    f.p95_error_m = bench::percentile(errors, 95.0);
  }
  f.wrong_person_fraction = tracking > 0 ? static_cast<double>(wrong) / tracking : 0.0;
  const double minutes = first_t >= 0.0 ? std::max(1e-9, (last_t - first_t) / 60.0) : 0.0;
  f.id_switches_per_min = minutes > 0.0 ? f.id_switches / minutes : 0.0;
  return f;
}

}  // namespace walkmate::followsim
