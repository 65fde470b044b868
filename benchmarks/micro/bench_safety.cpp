// The safety layer runs every 20 ms cycle after the blend: assess() + apply() on a complete,
// valid Pepper input (3 lasers x 15 beams, 2 sonars, 5 joints, contacts).
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "walkmate/safety/safety_monitor.hpp"

namespace {
using namespace walkmate;

StepInput input(double now, int k) {
  StepInput in;
  in.now = now;
  in.map_T_base = stamped(now, Pose2{});
  in.base_velocity = stamped(now, Twist2{});
  for (std::size_t l = 0; l < 3; ++l) {
    LaserFrame f;
    f.beam_count = 15;
    f.ranges.fill(2.0F);
    in.sensors.lasers[l] = stamped(now, f);
  }
  for (std::size_t s = 0; s < 2; ++s) in.sensors.sonars[s] = stamped(now, SonarReading{1.0F});
  in.sensors.contacts = stamped(now, ContactSensors{});
  JointSignals j;
  for (std::size_t i = 0; i < j.joints.size(); ++i) j.joints[i].current = 0.5 + 0.01 * std::sin(k + static_cast<double>(i));
  in.joints = stamped(now, j);
  return in;
}

void BM_SafetyAssessApply(benchmark::State& state) {
  SafetyMonitor m;
  m.configure({});
  std::vector<StepInput> pool;
  for (int k = 0; k < 1000; ++k) pool.push_back(input(0.02 * k, k));
  std::size_t k = 0;
  for (auto _ : state) {
    if (k == pool.size()) {  // the clock starts over: forget it (1 in 1000 iterations)
      k = 0;
      m.reset();
    }
    SafetyVerdict v;
    Twist2 cmd;
    m.assess(pool[k++], v);
    m.apply(v, {0.3, 0.0, 0.2}, 1.0, {1.0, 0.0}, cmd);
    benchmark::DoNotOptimize(cmd);
  }
}
}  // namespace

BENCHMARK(BM_SafetyAssessApply);
