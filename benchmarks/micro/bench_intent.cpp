// Cost of the intent estimator's real-time update() (called every 20 ms cycle), and of the body
// model's step that the simulator calls just as often.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "walkmate/body/body_model.hpp"
#include "walkmate/intent/intent_estimator.hpp"

namespace {

using namespace walkmate;

// Joint signals of a person walking with pushes and pauses, recorded once from the body model.
std::vector<JointSignals> recorded_walk(int samples) {
  body::BodyModel m;
  m.settle(1.0);
  std::vector<JointSignals> out;
  out.reserve(static_cast<std::size_t>(samples));
  for (int k = 0; k < samples; ++k) {
    const double t = k * 0.02;
    const double fx = (k % 250) < 200 ? 15.0 + 4.0 * std::sin(2.0 * kPi * 5.0 * t) : 0.0;
    m.step(0.02, body::Push{ContactPoint::back, {fx, 4.0 * std::sin(0.5 * t)}, 0.0, 0.0});
    out.push_back(m.signals());
  }
  return out;
}

void BM_IntentUpdate(benchmark::State& state) {
  const auto walk = recorded_walk(5000);
  intent::IntentEstimator est;
  est.configure(intent::IntentConfig{}, intent::PatientProfile{});
  double t = 0.0;
  const ContactSensors touch;
  // Calibrate on a quiet robot (the recording starts pushing at once).
  body::BodyModel quiet;
  quiet.settle(1.0);
  for (int k = 0; k < 60; ++k) {
    t += 0.02;
    quiet.step(0.02);
    (void)est.update(t, quiet.signals(), touch);
  }
  est.set_locked(false);
  std::size_t i = 0;
  for (auto _ : state) {
    t += 0.02;
    benchmark::DoNotOptimize(est.update(t, walk[i], touch));
    i = i + 1 == walk.size() ? 0 : i + 1;
  }
}
BENCHMARK(BM_IntentUpdate);

void BM_BodyModelStep20ms(benchmark::State& state) {
  body::BodyModel m;
  double t = 0.0;
  for (auto _ : state) {
    t += 0.02;
    m.step(0.02, body::Push{ContactPoint::back, {15.0 + 3.0 * std::sin(t), 2.0}, 0.0, 0.0});
    benchmark::DoNotOptimize(m.signals());
  }
}
BENCHMARK(BM_BodyModelStep20ms);

}  // namespace
