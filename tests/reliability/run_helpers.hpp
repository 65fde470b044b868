#pragma once
// One scenario through the full simulator with a probed controller, and the figures the
// reliability tests read from it (all from the run's StepRecords and probe records).
#include <functional>
#include <memory>
#include <string>

#include "reliability/probe_controller.hpp"
#include "walkmate/bench/metrics.hpp"
#include "walkmate/bench/runner.hpp"
#include "walkmate/sim/simulation.hpp"

namespace walkmate::reliability {

struct ProbedRun {
  Scenario scenario;
  sim::SimConfig config;
  sim::RunLog log;
  std::unique_ptr<ProbeController> probe;
  bench::RunMetrics metrics;
  std::vector<std::string> expect_failures;
};

/// A file of the default suite (maps/scenarios/<name>.yaml).
Scenario suite_scenario(const std::string& name);

/// Builds the named controller for s (or uses make() when given), wraps it in a probe (prepare()
/// may set it up before the run) and runs the simulation.
ProbedRun run_probed(const Scenario& s, const std::string& controller = "blend",
                     const std::function<void(ProbeController&)>& prepare = {},
                     const std::function<std::unique_ptr<Controller>(const bench::ControllerSetup&)>& make = {});

/// Planar speed of a twist (m/s).
double planar_speed(const Twist2& t);

/// Index of the first record at or after time t (records.size() when none).
std::size_t index_at(const sim::RunLog& log, double t);

}  // namespace walkmate::reliability
