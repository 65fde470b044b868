#pragma once
// The scenario's fault injection (spec `faults`), looked up per sensor name and time, and the
// rule every simulated source follows when a fault is active:
//   dropout  no new frames: the controller keeps the last one, its stamp ages;
//   stale    new values keep arriving but keep the stamp of the fault's start (a stuck clock);
//   noise    heavy noise on the values (the source applies it);
//   ghost    spurious returns (sonars, lasers: echoes that are not there);
//   freeze   (extension) the values stop changing while the stamp keeps advancing.
#include <optional>
#include <string>
#include <vector>

#include "walkmate/core/stamped.hpp"
#include "walkmate/scenario/scenario.hpp"

namespace walkmate::sim {

class FaultSchedule {
 public:
  FaultSchedule() = default;
  explicit FaultSchedule(std::vector<FaultSpec> faults) : faults_(std::move(faults)) {}
  /// The fault active on that sensor at time t (the first listed when several overlap).
  std::optional<FaultSpec::Kind> active(const std::string& sensor, double t) const noexcept;
  const std::vector<FaultSpec>& faults() const noexcept { return faults_; }

 private:
  std::vector<FaultSpec> faults_;
};

/// Publishes a new sample into a stamped channel under the active fault (noise and ghost are
/// value changes the caller already made, so they publish normally).
template <class T>
void publish(Stamped<T>& channel, double t, const T& value, std::optional<FaultSpec::Kind> fault) {
  if (!fault) {
    channel = Stamped<T>{t, value};
    return;
  }
  switch (*fault) {
    case FaultSpec::Kind::dropout: return;
    case FaultSpec::Kind::stale: channel.value = value; return;
    case FaultSpec::Kind::freeze: channel.stamp = t; return;
    case FaultSpec::Kind::noise:
    case FaultSpec::Kind::ghost: channel = Stamped<T>{t, value}; return;
  }
}

}  // namespace walkmate::sim
