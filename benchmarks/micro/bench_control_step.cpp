// The whole shared-control step (safety checks, live clearance window, intent, corridor hand-off,
// blend) on real inputs: the StepInputs of a simulated walk through the care home's corridor
// (laser returns from the true walls, the person's push as joint signals) are recorded once,
// then replayed into a fresh controller, one step per iteration. Reports p50/p99/max of the
// step's own duration; the goal is p99 <= 1 ms (1/20 of Pepper's 20 ms cycle). The
// cpu_ counters are the step thread's CPU time, which a shared machine's preemption does not
// inflate (the wall clock's p99 there is mostly other processes' time slices).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <ctime>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "walkmate/bench/runner.hpp"
#include "walkmate/controller/shared_controller.hpp"
#include "walkmate/map/occupancy_grid.hpp"
#include "walkmate/scenario/scenario.hpp"
#include "walkmate/sim/simulation.hpp"

namespace {
using namespace walkmate;

double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

// Forwards to the real controller and keeps every input it was given.
struct Recorder : Controller {
  std::unique_ptr<Controller> inner;
  std::vector<StepInput> inputs;
  const char* name() const noexcept override { return "recorder"; }
  void set_route(const std::vector<Vec2>& r) override { inner->set_route(r); }
  Status step(const StepInput& in, StepOutput& out) noexcept override {
    inputs.push_back(in);  // allocation here is the recorder's, outside the measured replay
    return inner->step(in, out);
  }
};

struct Recording {
  Scenario scenario;
  std::shared_ptr<OccupancyGrid> grid;
  std::vector<StepInput> inputs;
};

// One recording per scenario file (the same inputs replayed into either controller).
const Recording& recording(const char* file) {
  static std::map<std::string, Recording> recordings;
  if (auto found = recordings.find(file); found != recordings.end()) return found->second;
  return recordings[file] = [file] {
    Recording rec;
    rec.scenario = load_scenario(std::string(WALKMATE_MAPS_DIR) + "/scenarios/" + file);
    rec.grid = std::make_shared<OccupancyGrid>(load_map_server(rec.scenario.map_path));
    const SensorLayout layout = pepper_sensor_layout();
    Recorder recorder;
    recorder.inner = bench::make_controller("blend", bench::ControllerSetup{rec.scenario, *rec.grid, layout});
    recorder.set_route(rec.scenario.route);
    sim::Simulation(rec.scenario).run(recorder);
    rec.inputs = std::move(recorder.inputs);
    return rec;
  }();
}

// controller: a registry name (blend, blend_slsqp, blend_octomap).
void BM_ControlStep(benchmark::State& state, const char* file, const char* controller_name) {
  const Recording& rec = recording(file);
  const SensorLayout layout = pepper_sensor_layout();
  auto controller = bench::make_controller(controller_name, bench::ControllerSetup{rec.scenario, *rec.grid, layout});
  controller->set_route(rec.scenario.route);
  std::vector<double> durations, cpu;
  durations.reserve(rec.inputs.size() * 4);
  cpu.reserve(rec.inputs.size() * 4);
  StepOutput out;
  std::size_t i = 0;
  for (auto _ : state) {
    const double c0 = thread_cpu_s();
    controller->step(rec.inputs[i], out);
    cpu.push_back(thread_cpu_s() - c0);
    durations.push_back(out.step_duration_s);
    benchmark::DoNotOptimize(out.command);
    if (++i == rec.inputs.size()) {
      // Start the walk again with a fresh controller (the clock must not go backwards).
      state.PauseTiming();
      controller = bench::make_controller(controller_name, bench::ControllerSetup{rec.scenario, *rec.grid, layout});
      controller->set_route(rec.scenario.route);
      i = 0;
      state.ResumeTiming();
    }
  }
  std::sort(durations.begin(), durations.end());
  std::sort(cpu.begin(), cpu.end());
  const auto pct = [](const std::vector<double>& v, double q) {
    return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))] * 1e6;
  };
  state.counters["p50_us"] = pct(durations, 0.50);
  state.counters["p99_us"] = pct(durations, 0.99);
  state.counters["max_us"] = durations.back() * 1e6;
  state.counters["cpu_p50_us"] = pct(cpu, 0.50);
  state.counters["cpu_p99_us"] = pct(cpu, 0.99);
}

}  // namespace

// blend: the configured default (the exact blend, world_model hits); blend_slsqp: with the
// rotation-aware rule; blend_octomap: the window following the OctoMap world model.
BENCHMARK_CAPTURE(BM_ControlStep, care_home_corridor, "care_home_corridor_straight.yaml", "blend")->Iterations(20000);
BENCHMARK_CAPTURE(BM_ControlStep, care_home_corridor_slsqp, "care_home_corridor_straight.yaml", "blend_slsqp")
    ->Iterations(20000);
BENCHMARK_CAPTURE(BM_ControlStep, care_home_chair, "care_home_chair.yaml", "blend")->Iterations(20000);
BENCHMARK_CAPTURE(BM_ControlStep, care_home_corridor_octomap, "care_home_corridor_straight.yaml", "blend_octomap")
    ->Iterations(20000);
BENCHMARK_CAPTURE(BM_ControlStep, care_home_chair_octomap, "care_home_chair.yaml", "blend_octomap")->Iterations(20000);
