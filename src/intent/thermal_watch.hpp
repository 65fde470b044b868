#pragma once
// Watches the leg joints' temperature and the knee's load (docs/method.md finding 6) and reports what
// it sees: warm or heating fast, Pepper's own protection active, and whether to ask the person to
// lean less. It does not act on motion: the one thermal guard (speed factor, thermal stop) is the
// safety layer's (SafetyConfig::thermal). Inputs are only the joint signals.
#include "walkmate/core/sensor_data.hpp"
#include "walkmate/intent/intent_config.hpp"
#include "walkmate/intent/intent_estimator.hpp"

#include "intent/touch_supervisor.hpp"

namespace walkmate::intent::detail {

class ThermalWatch {
 public:
  void configure(const ThermalWatchConfig& c) noexcept;
  void update(double now, double dt, const JointSignals& j, EventSink& sink) noexcept;

  ThermalState state() const noexcept { return state_; }
  bool ask_less_load() const noexcept { return load_high_ || state_ != ThermalState::normal; }
  double temperature() const noexcept { return temperature_; }
  double trend() const noexcept { return trend_; }  ///< K/s
  double knee_rms_current() const noexcept;

 private:
  ThermalWatchConfig c_;
  ThermalState state_ = ThermalState::normal;
  double temperature_ = 0.0, previous_ = 0.0, trend_ = 0.0, mean_square_ = 0.0;
  bool started_ = false, load_high_ = false;
};

}  // namespace walkmate::intent::detail
