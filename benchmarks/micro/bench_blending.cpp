// The blend runs once per 20 ms cycle; goal: <= 20 us median for the blend alone. Inputs are a
// fixed pool of seeded random cycles (near and far obstacles, guard factors, all rules on) so
// that every active-set case is exercised; the counters report p50/p99 over the pool.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <random>
#include <vector>

#include "walkmate/blending/blender.hpp"

namespace {
using namespace walkmate;

// Closed-loop cycles: the previous command is the last output (as on the robot), the person's
// push changes now and then, the clearance shrinks with motion toward the obstacle and an
// obstacle sometimes appears closer (a person stepping in).
std::vector<BlendInput> make_pool(const BlendConfig& cfg, std::size_t n) {
  Blender b;
  b.configure(cfg);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0), f(0.0, 1.0);
  std::vector<BlendInput> pool;
  pool.reserve(n);
  BlendInput in;
  BlendOutput out;
  while (pool.size() < n) {
    if (pool.size() % 300 == 0) {  // a new walk
      in = BlendInput{};
      in.clearance_m = 0.5 + 2.0 * f(rng);
      const double a = 3.14159 * u(rng);
      in.obstacle_direction = {std::cos(a), std::sin(a)};
      in.speed_factor = f(rng) < 0.8 ? 1.0 : 0.5 + 0.5 * f(rng);
    }
    if (f(rng) < 0.05) in.intent = {0.2 + 0.4 * u(rng), 0.3 * u(rng), u(rng)};
    if (f(rng) < 0.05) {
      in.corridor_valid = f(rng) < 0.7;
      in.corridor = {0.35 * f(rng), 0.1 * u(rng), 0.5 * u(rng)};
    }
    if (f(rng) < 0.005) in.clearance_m = 0.6 * f(rng);
    pool.push_back(in);
    b.blend(in, out);
    in.clearance_m -= in.dt * dot(in.obstacle_direction, out.command.linear());
    in.previous = out.command;
  }
  return pool;
}

void run(benchmark::State& state, BlendConfig cfg) {
  Blender b;
  if (!b.configure(cfg).empty()) {
    state.SkipWithError("configure failed");
    return;
  }
  const auto pool = make_pool(cfg, 6000);
  std::vector<double> ns;
  ns.reserve(1 << 20);
  std::size_t i = 0;
  long evaluations = 0, fallbacks = 0;
  BlendOutput out;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    b.blend(pool[i], out);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(out);
    if (ns.size() < ns.capacity()) ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
    evaluations += out.evaluations;
    fallbacks += out.fallback != Fallback::none;
    i = (i + 1) % pool.size();
  }
  if (ns.empty()) return;
  std::sort(ns.begin(), ns.end());
  state.counters["p50_us"] = ns[ns.size() / 2] * 1e-3;
  state.counters["p99_us"] = ns[ns.size() * 99 / 100] * 1e-3;
  state.counters["evals"] = static_cast<double>(evaluations) / static_cast<double>(state.iterations());
  state.counters["fallback_rate"] = static_cast<double>(fallbacks) / static_cast<double>(state.iterations());
}

void BM_BlendExact(benchmark::State& state) {
  BlendConfig cfg;
  cfg.allow_backward = false;
  run(state, cfg);
}
void BM_BlendExactLateralOff(benchmark::State& state) {
  BlendConfig cfg;
  cfg.allow_backward = false;
  cfg.allow_lateral = false;
  cfg.accel_mode = AccelMode::per_axis;
  run(state, cfg);
}
void BM_BlendSlsqp(benchmark::State& state) {
  BlendConfig cfg;
  cfg.allow_backward = false;
  cfg.solver = BlendSolver::slsqp;
  run(state, cfg);
}
}  // namespace

BENCHMARK(BM_BlendExact);
BENCHMARK(BM_BlendExactLateralOff);
BENCHMARK(BM_BlendSlsqp);
