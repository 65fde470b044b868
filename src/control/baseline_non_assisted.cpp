// The non-assisted baseline (docs/method.md section 3): the robot complies with the push and nothing
// else. Also the intent-to-command path the reactive baseline scales.
#include "walkmate/control/baseline_controllers.hpp"

namespace walkmate {

void NonAssistedController::configure(const BaselineConfig& config) {
  config_ = config;
  config_.intent.limits = config.limits;
  intent_.configure(config_.intent, config_.profile);
  previous_ = {};
  last_now_ = -1.0;
  configured_ = true;
}

Status NonAssistedController::drive(const StepInput& in, StepOutput& out, double scale) noexcept {
  const double dt = last_now_ < 0.0 ? config_.intent.sample_period : in.now - last_now_;
  if (!configured_) {
    out.command = {};
    out.status = Status::not_configured;
    return out.status;
  }
  if (!(dt > 0.0) || !std::isfinite(in.now)) {
    out.command = limit_command({}, previous_, config_.limits, config_.intent.sample_period);
    previous_ = out.command;
    out.status = Status::input_invalid_time;
    return out.status;
  }
  last_now_ = in.now;
  Status status = Status::ok;
  Twist2 wanted{};
  if (!in.joints.fresh(in.now, 0.1)) {
    status = Status::input_stale_joints;
  } else {
    const intent::IntentOutput io = intent_.update(in.now, in.joints.value, in.sensors.contacts.value);
    out.intent = io.u_h;
    out.intent_confidence = io.confidence;
    out.push_force_n = io.push_magnitude;
    out.push_force = io.push_force;
    status = io.status;
    if (is_ok(status)) wanted = {io.u_h.vx * scale, io.u_h.vy * scale, io.u_h.omega * scale};
  }
  out.command = limit_command(wanted, previous_, config_.limits, dt);
  out.active_constraint = out.command.vx != wanted.vx || out.command.vy != wanted.vy || out.command.omega != wanted.omega
                              ? ActiveConstraint::acceleration
                              : ActiveConstraint::none;
  if (!is_ok(status)) out.active_constraint = ActiveConstraint::stop;
  previous_ = out.command;
  out.status = status;
  return status;
}

Status NonAssistedController::step(const StepInput& in, StepOutput& out) noexcept {
  out.compliance = 1.0;
  return drive(in, out, 1.0);
}

}  // namespace walkmate
