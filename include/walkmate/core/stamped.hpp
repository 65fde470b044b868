#pragma once
// Time-stamped inputs. Every input to the control step carries the time it was measured, in
// seconds on the controller's clock, so that staleness can be judged per source.
#include <cmath>
#include <limits>

namespace walkmate {

template <class T>
struct Stamped {
  /// Measurement time in seconds; NaN means "never received".
  double stamp = std::numeric_limits<double>::quiet_NaN();
  T value{};

  constexpr bool received() const { return stamp == stamp; }  // false for NaN
  /// Received, not from the future (beyond a small clock tolerance) and not older than timeout.
  bool fresh(double now, double timeout, double future_tolerance = 1e-3) const {
    return received() && std::isfinite(stamp) && stamp <= now + future_tolerance && now - stamp <= timeout;
  }
  double age(double now) const { return now - stamp; }
};

template <class T>
Stamped<T> stamped(double stamp, const T& value) {
  return Stamped<T>{stamp, value};
}

}  // namespace walkmate
