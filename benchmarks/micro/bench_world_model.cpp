// The live window's world model (issue 20): one full Pepper sensor frame (3 lasers, 2 sonars,
// the infrared spots and bumpers, every source with a new stamp) into LocalClearanceMap, with
// world_model hits (the window's own ring) and octomap (the OctoMap, its change detection, the
// window following the changed columns). The base drives down a 2 m corridor with pillars at
// 0.5 m/s, one frame per 0.15 s (the lasers' rate). Goal: octomap <= 300 us per frame.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "walkmate/clearance/local_clearance_map.hpp"

namespace {
using namespace walkmate;

// Range along a ray in the corridor: walls at y = +-1 m, a 0.2 m pillar every 2 m on y = 0.6.
double cast(Vec2 o, Vec2 d) {
  double best = std::numeric_limits<double>::infinity();
  if (d.y > 1e-9) best = std::min(best, (1.0 - o.y) / d.y);
  if (d.y < -1e-9) best = std::min(best, (-1.0 - o.y) / d.y);
  const double x0 = std::floor(o.x / 2.0) * 2.0;
  for (double px = x0 - 4.0; px <= x0 + 6.0; px += 2.0) {
    const Vec2 oc = o - Vec2{px + 1.0, 0.6};
    const double b = dot(oc, d), disc = b * b - (squared_norm(oc) - 0.04);
    if (disc >= 0.0 && -b - std::sqrt(disc) > 0.0) best = std::min(best, -b - std::sqrt(disc));
  }
  return best;
}

SensorFrame frame_at(const SensorLayout& layout, const Pose2& base, double stamp) {
  SensorFrame f;
  for (std::size_t i = 0; i < layout.lasers.size(); ++i) {
    const LaserSpec& spec = layout.lasers[i];
    const Pose2 s = base * spec.base_T_sensor;
    LaserFrame l;
    l.beam_count = spec.beam_count;
    for (int b = 0; b < spec.beam_count; ++b) {
      const double a = s.yaw + spec.beam_angle(b);
      const double r = cast(s.position(), {std::cos(a), std::sin(a)});
      l.ranges[static_cast<std::size_t>(b)] = static_cast<float>(r < spec.range_max_m ? r : std::numeric_limits<double>::infinity());
    }
    f.lasers[i] = stamped(stamp, l);
  }
  for (std::size_t i = 0; i < layout.sonars.size(); ++i) {
    const SonarSpec& spec = layout.sonars[i];
    const Pose2 s = base * spec.base_T_sensor;
    SonarReading r;
    r.range = static_cast<float>(std::min(cast(s.position(), {std::cos(s.yaw), std::sin(s.yaw)}), spec.range_max_m));
    f.sonars[i] = stamped(stamp, r);
  }
  ContactSensors c;
  c.infrared[0] = true;  // one spot firing, one silent: both models run
  c.bumpers[2] = true;   // and a bumper pressed
  f.contacts = stamped(stamp, c);
  return f;
}

void BM_PepperFrameIntoWindow(benchmark::State& state) {
  const SensorLayout layout = pepper_sensor_layout();
  LocalClearanceConfig config;
  config.world_model = state.range(0) == 0 ? WorldModel::hits : WorldModel::octomap;
  config.use_infrared = true;  // every source of the frame (octomap; hits has no infrared model)
  config.use_sonars = state.range(1) != 0;
  LocalClearanceMap window;
  window.configure(config, Footprint(FootprintConfig{}), layout, nullptr);
  double t = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    t += 0.15;
    const Pose2 base{std::fmod(0.5 * t, 400.0), 0.0, 0.0};
    const SensorFrame f = frame_at(layout, base, t);
    state.ResumeTiming();
    benchmark::DoNotOptimize(window.update(t, base, f));
  }
  state.SetLabel(std::string(state.range(0) == 0 ? "hits" : "octomap") + (state.range(1) != 0 ? "" : ", no sonars"));
  state.counters["live_cells"] = window.live_cells();
}
BENCHMARK(BM_PepperFrameIntoWindow)->Args({0, 1})->Args({1, 1})->Args({1, 0})->Unit(benchmark::kMicrosecond)->Iterations(3000);

}  // namespace


