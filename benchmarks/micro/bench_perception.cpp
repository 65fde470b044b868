// Perception timing goals (docs/ARCHITECTURE.md; issue 3): one full Pepper sensor frame inserted into the
// live map <= 300 us median, one 720-beam scan <= 1 ms; the FR079 log replayed (scans per
// second); the live map's memory after a simulated 30-minute session (counter memory_MB).
#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>
#include <vector>

#include "walkmate/perception/carmen_log.hpp"
#include "walkmate/perception/live_map.hpp"

namespace {

using namespace walkmate;

struct Circle {
  Vec2 c;
  double r;
};
struct Segment {
  Vec2 a, b;
};

// A small world: wall segments and round people.
struct World {
  std::vector<Segment> walls;
  std::vector<Circle> people;

  double cast(Vec2 o, Vec2 d) const {
    double best = std::numeric_limits<double>::infinity();
    for (const Circle& p : people) {
      const Vec2 oc = o - p.c;
      const double b = dot(oc, d), disc = b * b - (squared_norm(oc) - p.r * p.r);
      if (disc >= 0.0) {
        const double t = -b - std::sqrt(disc);
        if (t > 0.0) best = std::min(best, t);
      }
    }
    for (const Segment& s : walls) {
      const Vec2 e = s.b - s.a;
      const double den = cross(d, e);
      if (std::fabs(den) < 1e-12) continue;
      const Vec2 w = s.a - o;
      const double t = cross(w, e) / den, u = cross(w, d) / den;
      if (t > 0.0 && u >= 0.0 && u <= 1.0) best = std::min(best, t);
    }
    return best;
  }
};

// A rectangular ring corridor (outer 24 x 12 m, 2 m wide), like a care-home floor.
World ring_world() {
  World w;
  auto box = [&w](double x0, double y0, double x1, double y1) {
    w.walls.push_back({{x0, y0}, {x1, y0}});
    w.walls.push_back({{x1, y0}, {x1, y1}});
    w.walls.push_back({{x1, y1}, {x0, y1}});
    w.walls.push_back({{x0, y1}, {x0, y0}});
  };
  box(0, 0, 24, 12);
  box(2, 2, 22, 10);
  return w;
}

// Position along the ring corridor's centre line (perimeter 64 m) at arc length s.
Pose2 ring_pose(double s) {
  s = std::fmod(s, 64.0);
  if (s < 22.0) return {1.0 + s, 1.0, 0.0};
  s -= 22.0;
  if (s < 10.0) return {23.0, 1.0 + s, kPi / 2};
  s -= 10.0;
  if (s < 22.0) return {23.0 - s, 11.0, kPi};
  s -= 22.0;
  return {1.0, 11.0 - s, -kPi / 2};
}

SensorFrame pepper_frame(const SensorLayout& layout, const World& w, const Pose2& base, double t) {
  SensorFrame f;
  for (std::size_t l = 0; l < layout.lasers.size(); ++l) {
    const LaserSpec& s = layout.lasers[l];
    const Pose2 m = base * s.base_T_sensor;
    LaserFrame lf;
    lf.beam_count = s.beam_count;
    for (int i = 0; i < s.beam_count; ++i) {
      const double a = m.yaw + s.beam_angle(i);
      lf.ranges[static_cast<std::size_t>(i)] = static_cast<float>(w.cast(m.position(), {std::cos(a), std::sin(a)}));
    }
    f.lasers[l] = stamped(t, lf);
  }
  for (std::size_t i = 0; i < layout.sonars.size(); ++i) {
    const Pose2 m = base * layout.sonars[i].base_T_sensor;
    f.sonars[i] = stamped(t, SonarReading{static_cast<float>(w.cast(m.position(), {std::cos(m.yaw), std::sin(m.yaw)}))});
  }
  ContactSensors c;
  for (std::size_t i = 0; i < layout.infrared.size(); ++i) {
    const Pose2 m = base * layout.infrared[i].base_T_sensor;
    c.infrared[i] = w.cast(m.position(), {std::cos(m.yaw), std::sin(m.yaw)}) < layout.infrared[i].range_m;
  }
  f.contacts = stamped(t, c);
  return f;
}

// One full Pepper frame: 3 lasers x 15 beams, 2 sonars, 2 infrared spots, 3 bumpers.
void BM_PepperFrameInsert(benchmark::State& state) {
  const SensorLayout layout = pepper_sensor_layout();
  World w = ring_world();
  w.people.push_back({{6.0, 1.2}, 0.25});
  LiveMap map;
  map.configure(PerceptionConfig{}, layout);
  // Precompute frames along 6 m of corridor (there and back), so the map sees changing views.
  std::vector<std::pair<Pose2, SensorFrame>> frames;
  for (int i = 0; i < 240; ++i) {
    const double s = i < 120 ? 0.05 * i : 0.05 * (240 - i);
    const Pose2 base = ring_pose(2.0 + s);
    frames.emplace_back(base, pepper_frame(layout, w, base, 0.0));
  }
  double t = 0.0;
  std::size_t k = 0;
  for (auto _ : state) {
    SensorFrame& f = frames[k % frames.size()].second;
    t += 0.15;
    for (auto& l : f.lasers) l.stamp = t;
    for (auto& s : f.sonars) s.stamp = t;
    f.contacts.stamp = t;
    const Status st = map.insert(f, frames[k % frames.size()].first);
    benchmark::DoNotOptimize(st);
    ++k;
    if (k % 64 == 0) {
      state.PauseTiming();
      map.maintain(t, frames[k % frames.size()].first.position());
      state.ResumeTiming();
    }
  }
  state.counters["leaves"] = static_cast<double>(map.leaf_count());
}
BENCHMARK(BM_PepperFrameInsert)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);

// A 720-beam 360 degree scan (0.5 deg steps) in a room, 8 m usable range.
void BM_Scan720(benchmark::State& state) {
  World w = ring_world();
  w.people.push_back({{4.0, 1.5}, 0.25});
  PerceptionConfig cfg;
  cfg.max_scan_range_m = 8.0;
  LiveMap map;
  SensorLayout layout;
  map.configure(cfg, layout);
  std::vector<std::vector<float>> scans;
  std::vector<Pose2> poses;
  for (int i = 0; i < 100; ++i) {
    const Pose2 p = ring_pose(0.1 * i);
    std::vector<float> r(720);
    for (int b = 0; b < 720; ++b) {
      const double a = p.yaw - kPi + b * kPi / 360;
      r[static_cast<std::size_t>(b)] = static_cast<float>(w.cast(p.position(), {std::cos(a), std::sin(a)}));
    }
    scans.push_back(std::move(r));
    poses.push_back(p);
  }
  double t = 0.0;
  std::size_t k = 0;
  std::size_t mean_range_cells = 0;
  for (const auto& r : scans[0]) mean_range_cells += static_cast<std::size_t>(std::min(8.0f, r) / 0.05f);
  for (auto _ : state) {
    const std::size_t i = k++ % scans.size();
    ScanView v;
    v.map_T_sensor = poses[i];
    v.height_m = 0.2;
    v.angle_min = -kPi;
    v.angle_increment = kPi / 360;
    v.ranges = scans[i].data();
    v.count = 720;
    v.range_max_m = 30.0;
    t += 0.1;
    benchmark::DoNotOptimize(map.insert_scan(v, t));
  }
  state.counters["ray_cells"] = static_cast<double>(mean_range_cells);
}
BENCHMARK(BM_Scan720)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);

// maintain() (decay, rolling bounds, inner nodes, prune) on a live map in steady state after
// 2 minutes of walking; it runs at 1-2 Hz on the mapping thread, never per scan.
void BM_Maintain(benchmark::State& state) {
  const SensorLayout layout = pepper_sensor_layout();
  World w = ring_world();
  LiveMap map;
  map.configure(PerceptionConfig{}, layout);
  double t = 0.0;
  for (; t < 120.0; t += 1.0 / 6.66) {
    const Pose2 base = ring_pose(0.35 * t);
    map.insert(pepper_frame(layout, w, base, t), base);
    if (std::fmod(t, 0.5) < 1.0 / 6.66) map.maintain(t, base.position());
  }
  const Vec2 robot = ring_pose(0.35 * t).position();
  for (auto _ : state) {
    t += 0.5;
    map.maintain(t, robot);
    state.PauseTiming();
    // Keep the map at its size: re-observe what decay took.
    for (int k = 0; k < 3; ++k) {
      const Pose2 base = ring_pose(0.35 * (t - 1.0) + 0.05 * k);
      map.insert(pepper_frame(layout, w, base, t + 0.1 * k), base);
    }
    state.ResumeTiming();
  }
  state.counters["leaves"] = static_cast<double>(map.leaf_count());
}
BENCHMARK(BM_Maintain)->Unit(benchmark::kMicrosecond);

// The whole FR079 log (4,791 scans of 360 beams, 20 m usable range) into one map.
void BM_Fr079Replay(benchmark::State& state) {
  static const CarmenLog log = read_carmen_log(WALKMATE_MAPS_DIR "/laser/fr079_corrected.log");
  PerceptionConfig cfg;
  cfg.decay_time_s = 0.0;
  cfg.rolling_half_extent_m = 0.0;
  for (auto _ : state) {
    LiveMap map;
    map.configure(cfg, SensorLayout{});
    for (const CarmenScan& s : log.scans) benchmark::DoNotOptimize(map.insert_scan(carmen_scan_view(s, 0.3), s.stamp));
    map.maintain(log.scans.back().stamp, Vec2{});
    state.counters["memory_MB"] = static_cast<double>(map.memory_bytes()) / 1e6;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * log.scans.size()));
}
BENCHMARK(BM_Fr079Replay)->Unit(benchmark::kMillisecond)->Iterations(1);

// 30 simulated minutes walking the ring corridor at 0.35 m/s with three people about: lasers
// at 6.66 Hz, sonars and contacts with them, maintain() at 2 Hz. Reports the live map's memory.
void BM_Session30Min(benchmark::State& state) {
  const SensorLayout layout = pepper_sensor_layout();
  for (auto _ : state) {
    LiveMap map;
    map.configure(PerceptionConfig{}, layout);
    World w = ring_world();
    w.people = {{{5, 1}, 0.25}, {{23, 6}, 0.25}, {{12, 11}, 0.25}};
    const double dt = 1.0 / 6.66;
    double next_maintain = 0.0, peak = 0.0;
    for (double t = 0.0; t < 1800.0; t += dt) {
      const Pose2 base = ring_pose(0.35 * t);
      // People drift along the corridor so their old places must be forgotten.
      w.people[0].c = ring_pose(0.35 * t + 2.0 + std::sin(0.1 * t)).position();
      w.people[1].c = ring_pose(64.0 - std::fmod(0.5 * t, 64.0)).position();
      w.people[2].c = ring_pose(0.2 * t + 30.0).position();
      map.insert(pepper_frame(layout, w, base, t), base);
      if (t >= next_maintain) {
        map.maintain(t, base.position());
        next_maintain += 0.5;
        peak = std::max(peak, static_cast<double>(map.memory_bytes()));
      }
    }
    state.counters["memory_MB"] = static_cast<double>(map.memory_bytes()) / 1e6;
    state.counters["peak_memory_MB"] = peak / 1e6;
    state.counters["leaves"] = static_cast<double>(map.leaf_count());
  }
}
BENCHMARK(BM_Session30Min)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
