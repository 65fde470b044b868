#include "intent/thermal_watch.hpp"

#include <algorithm>
#include <cmath>

namespace walkmate::intent::detail {

void ThermalWatch::configure(const ThermalWatchConfig& c) noexcept {
  c_ = c;
  state_ = ThermalState::normal;
  temperature_ = previous_ = trend_ = mean_square_ = 0.0;
  started_ = load_high_ = false;
}

double ThermalWatch::knee_rms_current() const noexcept { return std::sqrt(mean_square_); }

void ThermalWatch::update(double now, double dt, const JointSignals& j, EventSink& sink) noexcept {
  // The legs carry the person's load; the hottest of them decides.
  double t = j[JointId::knee_pitch].temperature;
  int status = j[JointId::knee_pitch].temperature_status;
  for (JointId id : {JointId::hip_pitch, JointId::hip_roll}) {
    t = std::max(t, j[id].temperature);
    status = std::max(status, j[id].temperature_status);
  }
  const double i = j[JointId::knee_pitch].current;
  if (!started_) {
    started_ = true;
    previous_ = temperature_ = t;
    mean_square_ = i * i;
  }
  temperature_ = t;
  if (dt > 0.0) {
    const double a_trend = dt / (c_.trend_time_constant + dt);
    trend_ += a_trend * ((t - previous_) / dt - trend_);
    const double a_load = dt / (c_.load_time_constant + dt);
    mean_square_ += a_load * (i * i - mean_square_);
  }
  previous_ = t;

  // Trend-based early warning only near the warning band, so a cold robot warming up from
  // ambient (fast at first, first order) does not warn.
  const bool near = t >= c_.warn_temperature - 10.0;
  const bool heading_over = near && trend_ > 1e-4 && (c_.limit_temperature - t) / trend_ < c_.prediction_horizon;

  ThermalState next = state_;
  if (status >= 2) {
    next = ThermalState::critical;
  } else if (t >= c_.warn_temperature || status >= 1 || heading_over) {
    next = ThermalState::warning;
  } else if (t < c_.warn_temperature - c_.recover_hysteresis && !heading_over) {
    next = ThermalState::normal;
  } else if (state_ == ThermalState::critical) {
    next = ThermalState::warning;
  }
  if (next != state_) {
    const IntentEventType e = next == ThermalState::critical  ? IntentEventType::thermal_critical
                              : next == ThermalState::warning ? IntentEventType::thermal_warning
                                                              : IntentEventType::thermal_recovered;
    if (!(next == ThermalState::warning && state_ == ThermalState::critical)) sink.raise(now, e, t);
    state_ = next;
  }

  const double rms = std::sqrt(mean_square_);
  if (!load_high_ && rms > c_.load_warn_current) {
    load_high_ = true;
    sink.raise(now, IntentEventType::reduce_load, rms);
  } else if (load_high_ && rms < 0.85 * c_.load_warn_current) {
    load_high_ = false;
    sink.raise(now, IntentEventType::load_normal, rms);
  }
}

}  // namespace walkmate::intent::detail
