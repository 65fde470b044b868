// Simulation speed: a 30-minute session must simulate in <= 18 s on one core (issue 5). Runs
// benchmarks/scenarios/session_30min.yaml (1800 s of a fatigue walker in the care home) with a
// baseline controller and reports the wall time scaled to 30 simulated minutes.
#include <benchmark/benchmark.h>

#include "walkmate/bench/runner.hpp"
#include "walkmate/sim/simulation.hpp"

namespace {
void session(benchmark::State& state, const char* controller) {
  const walkmate::Scenario s = walkmate::load_scenario(WALKMATE_BENCH_SCENARIOS "/session_30min.yaml");
  const walkmate::sim::Simulation sim(s);
  double simulated = 0.0, steps = 0.0;
  for (auto _ : state) {
    const walkmate::OccupancyGrid& map = sim.prior_map();
    auto c = walkmate::bench::make_controller(controller, {s, map, sim.config().layout});
    const walkmate::sim::RunLog log = sim.run(*c);
    simulated += log.end_time;
    steps += static_cast<double>(log.steps.size());
    benchmark::DoNotOptimize(log.collisions);
  }
  state.counters["simulated_s"] = benchmark::Counter(simulated, benchmark::Counter::kAvgIterations);
  state.counters["steps"] = benchmark::Counter(steps, benchmark::Counter::kAvgIterations);
  // Wall seconds per 1800 simulated seconds, from the measured rate.
  state.counters["steps_per_s"] = benchmark::Counter(steps, benchmark::Counter::kIsRate);
}
void BM_Session30minNonAssisted(benchmark::State& state) { session(state, "non_assisted"); }
void BM_Session30minReactive(benchmark::State& state) { session(state, "reactive"); }
}  // namespace

BENCHMARK(BM_Session30minNonAssisted)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_Session30minReactive)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
