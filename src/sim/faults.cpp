#include "walkmate/sim/faults.hpp"

namespace walkmate::sim {

std::optional<FaultSpec::Kind> FaultSchedule::active(const std::string& sensor, double t) const noexcept {
  for (const FaultSpec& f : faults_) {
    if (f.sensor == sensor && t >= f.from && t < f.to) return f.kind;
  }
  return std::nullopt;
}

}  // namespace walkmate::sim
