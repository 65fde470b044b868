#include "reliability/run_helpers.hpp"

#include <cmath>

namespace walkmate::reliability {

Scenario suite_scenario(const std::string& name) {
  return load_scenario(std::string(WALKMATE_MAPS_DIR) + "/scenarios/" + name + ".yaml");
}

ProbedRun run_probed(const Scenario& s, const std::string& controller,
                     const std::function<void(ProbeController&)>& prepare,
                     const std::function<std::unique_ptr<Controller>(const bench::ControllerSetup&)>& make) {
  ProbedRun r;
  r.scenario = s;
  const sim::Simulation simulation(s);
  r.config = simulation.config();
  const bench::ControllerSetup setup{simulation.scenario(), simulation.prior_map(), simulation.config().layout};
  std::unique_ptr<Controller> inner = make ? make(setup) : bench::make_controller(controller, setup);
  const auto steps = static_cast<std::size_t>(std::ceil(s.duration / r.config.dt)) + 2;
  r.probe = std::make_unique<ProbeController>(std::move(inner), steps);
  if (prepare) prepare(*r.probe);
  r.log = simulation.run(*r.probe);
  r.metrics = bench::compute_metrics(s, r.log, r.config);
  r.expect_failures = bench::check_expect(s, r.metrics);
  return r;
}

double planar_speed(const Twist2& t) { return std::hypot(t.vx, t.vy); }

std::size_t index_at(const sim::RunLog& log, double t) {
  for (std::size_t k = 0; k < log.steps.size(); ++k) {
    if (log.steps[k].t >= t - 1e-9) return k;
  }
  return log.steps.size();
}

}  // namespace walkmate::reliability
