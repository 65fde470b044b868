// Simulation speed (issue 19): whole walks with the full shared controller (`blend`, planning
// inline) must simulate at >= 100x real time on one core, a 30-minute session in <= 18 s. Each row
// runs one walk per iteration, as a results.json row does (controller set-up and simulation; the
// map is loaded once, outside the timing), and reports sim_speed = simulated s / wall s, and
// sim_speed_cpu = simulated s / CPU s of the thread (the figure a loaded machine does not skew).
// The baseline rows keep the 30-minute session of issue 5 with the cheaper controllers.
#include <benchmark/benchmark.h>

#include <ctime>
#include <optional>
#include <string>

#include "walkmate/bench/runner.hpp"
#include "walkmate/sim/simulation.hpp"

namespace {

double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

walkmate::Scenario scenario(const std::string& path, std::optional<walkmate::ControlMode> mode = std::nullopt,
                            std::optional<walkmate::UserProfile> profile = std::nullopt) {
  walkmate::Scenario s = walkmate::load_scenario(path);
  if (mode) s.mode = *mode;
  if (profile) s.user.profile = *profile;
  return s;
}

void walk(benchmark::State& state, const walkmate::Scenario& s, const char* controller) {
  const walkmate::sim::Simulation sim(s);
  double simulated = 0.0, steps = 0.0, cpu = 0.0;
  for (auto _ : state) {
    const double c0 = thread_cpu_s();
    auto c = walkmate::bench::make_controller(controller, {s, sim.prior_map(), sim.config().layout});
    const walkmate::sim::RunLog log = sim.run(*c);
    cpu += thread_cpu_s() - c0;
    simulated += log.end_time;
    steps += static_cast<double>(log.steps.size());
    benchmark::DoNotOptimize(log.collisions);
  }
  state.counters["simulated_s"] = benchmark::Counter(simulated, benchmark::Counter::kAvgIterations);
  state.counters["steps"] = benchmark::Counter(steps, benchmark::Counter::kAvgIterations);
  state.counters["steps_per_s"] = benchmark::Counter(steps, benchmark::Counter::kIsRate);
  // Simulated seconds per (real, as UseRealTime measures) second.
  state.counters["sim_speed"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["sim_speed_cpu"] = cpu > 0.0 ? simulated / cpu : 0.0;
}

const std::string kSuite = WALKMATE_MAPS_DIR "/scenarios";
const std::string kSessions = WALKMATE_BENCH_SCENARIOS;

// Whole walks of the default suite: pushed past the unmapped chair (80 s), and following a
// crutch user round the corner (80 s).
void BM_PushedWalkBlend(benchmark::State& state) { walk(state, scenario(kSuite + "/care_home_chair.yaml"), "blend"); }
void BM_FollowWalkBlend(benchmark::State& state) {
  walk(state, scenario(kSuite + "/follow_care_home_corner_crutch.yaml"), "blend");
}
void BM_FollowCrowdWalkBlend(benchmark::State& state) {
  walk(state, scenario(kSuite + "/follow_care_home_zara_crowd.yaml"), "blend");
}
// 30-minute sessions: a fatigue walker pushing up the corridors, the steady walker's loop, and
// the crutch user followed round the same loop.
void BM_Session30minBlend(benchmark::State& state) { walk(state, scenario(kSessions + "/session_30min.yaml"), "blend"); }
void BM_SessionLoop30minBlend(benchmark::State& state) {
  walk(state, scenario(kSessions + "/session_loop_30min.yaml"), "blend");
}
void BM_SessionFollow30minBlend(benchmark::State& state) {
  walk(state, scenario(kSessions + "/session_follow_30min.yaml"), "blend");
}
void BM_Session30minNonAssisted(benchmark::State& state) {
  walk(state, scenario(kSessions + "/session_30min.yaml"), "non_assisted");
}
void BM_Session30minReactive(benchmark::State& state) { walk(state, scenario(kSessions + "/session_30min.yaml"), "reactive"); }
}  // namespace

BENCHMARK(BM_PushedWalkBlend)->Unit(benchmark::kSecond)->Iterations(3)->UseRealTime();
BENCHMARK(BM_FollowWalkBlend)->Unit(benchmark::kSecond)->Iterations(3)->UseRealTime();
BENCHMARK(BM_FollowCrowdWalkBlend)->Unit(benchmark::kSecond)->Iterations(3)->UseRealTime();
BENCHMARK(BM_Session30minBlend)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_SessionLoop30minBlend)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_SessionFollow30minBlend)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_Session30minNonAssisted)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_Session30minReactive)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
