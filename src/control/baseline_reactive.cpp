// The reactive baseline: the non-assisted command scaled by R_c(d) (docs/method.md section 2, eq. 5)
// with d the robot's own clearance estimate. It slows everything near anything, including
// motion away from the obstacle: the blend is expected to do better.
#include "walkmate/control/baseline_controllers.hpp"

namespace walkmate {

void ReactiveController::configure(const BaselineConfig& config, const OccupancyGrid& prior_map) {
  NonAssistedController::configure(config);
  clearance_.configure(prior_map, config);
  law_ = ComplianceLaw(config.compliance);
}

Status ReactiveController::step(const StepInput& in, StepOutput& out) noexcept {
  if (!in.map_T_base.fresh(in.now, config_.odometry_timeout_s) || !is_finite(in.map_T_base.value)) {
    // Without a pose the map part of the clearance is unknown: hold still.
    out.compliance = 0.0;
    drive(in, out, 0.0);
    out.status = Status::input_stale_odometry;
    return out.status;
  }
  return drive(in, out, clearance_.compliance(law_, in, out));
}

}  // namespace walkmate
