// The follow-mode baseline: the follow module's target twist, limited and scaled by R_c(d).
#include "walkmate/control/baseline_controllers.hpp"

namespace walkmate {

void FollowReactiveController::configure(const BaselineConfig& config, const OccupancyGrid& prior_map) {
  config_ = config;
  follower_.configure(config.layout, config.follower, config.limits);
  clearance_.configure(prior_map, config);
  follower_.set_geometry(Footprint(config.footprint), clearance_.prior_field());
  law_ = ComplianceLaw(config.compliance);
  previous_ = {};
  last_now_ = -1.0;
  configured_ = true;
}

Status FollowReactiveController::step(const StepInput& in, StepOutput& out) noexcept {
  if (!configured_) {
    out.command = {};
    out.status = Status::not_configured;
    return out.status;
  }
  const double dt = last_now_ < 0.0 ? 0.02 : in.now - last_now_;
  if (!(dt > 0.0)) {
    out.status = Status::input_invalid_time;
    return out.status;
  }
  last_now_ = in.now;
  Twist2 wanted{};
  out.followed_person = FollowedPersonOutput{};
  Status status = Status::ok;
  if (!in.map_T_base.fresh(in.now, config_.odometry_timeout_s) || !is_finite(in.map_T_base.value)) {
    status = Status::input_stale_odometry;
    out.compliance = 0.0;
  } else {
    // The therapist's designation arrives as an external observation; take it when nobody is
    // designated yet.
    if (follower_.target().state() == TargetState::none && in.person.fresh(in.now, config_.follower.person_timeout_s)) {
      follower_.designate_observed(in.person);
    }
    Twist2 u;
    status = follower_.step(in.now, in.map_T_base.value, in.sensors, in.person, u);
    const FollowedPerson& target = follower_.target();
    out.followed_person = {target.track_id(), target.state() == TargetState::tracking, target.predicted_position(in.now)};
    out.intent = u;
    const double rc = clearance_.compliance(law_, in, out);
    if (is_ok(status)) wanted = {u.vx * rc, u.vy * rc, u.omega * rc};
  }
  out.command = limit_command(wanted, previous_, config_.limits, dt);
  previous_ = out.command;
  out.status = status;
  return status;
}

}  // namespace walkmate
