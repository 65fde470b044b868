// The blend runs once per 20 ms cycle; goal: <= 20 us median for the blend alone. Inputs are a
// fixed pool of seeded random cycles (near and far obstacles, guard factors, all rules on) so
// that every active-set case is exercised; the counters report p50/p99 over the pool, of the
// wall clock and of this thread's CPU time (which a shared machine's preemption does not inflate).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <random>
#include <vector>

#include "walkmate/blending/blender.hpp"
#include "walkmate/clearance/footprint.hpp"

namespace {
using namespace walkmate;

double thread_cpu_ns() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e9 + static_cast<double>(t.tv_nsec);
}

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

// Walks beside a wall while turning (toward it and away): the cycles where the rotation-aware
// rule cuts the exact answer off, i.e. where the blend asks NLopt; only those are kept.
std::vector<BlendInput> make_turning_pool(const BlendConfig& cfg, std::size_t n) {
  Blender b;
  b.configure(cfg);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0), f(0.0, 1.0);
  std::vector<BlendInput> pool;
  pool.reserve(n);
  BlendInput in;
  BlendOutput out;
  for (long k = 0; pool.size() < n && k < 50000000; ++k) {
    if (k % 200 == 0) {  // a new walk beside a wall
      in = BlendInput{};
      in.clearance_m = 0.15 + 0.4 * f(rng);
      const double a = (u(rng) > 0.0 ? 1.0 : -1.0) * (1.57 + 0.6 * u(rng));
      in.obstacle_direction = {std::cos(a), std::sin(a)};
      in.intent = {0.3 * f(rng), 0.0, 1.0 * u(rng)};
      in.corridor = in.intent;
      in.corridor_valid = true;
    }
    b.blend(in, out);
    if (out.slsqp_called) pool.push_back(in);
    in.clearance_m = std::max(0.0, in.clearance_m - in.dt * dot(in.obstacle_direction, out.command.linear()));
    in.obstacle_direction = rotate(in.obstacle_direction, -in.dt * out.command.omega);
    in.previous = out.command;
  }
  return pool;
}

void run(benchmark::State& state, BlendConfig cfg, bool turning = false) {
  Blender b;
  if (!b.configure(cfg).empty()) {
    state.SkipWithError("configure failed");
    return;
  }
  const auto pool = turning ? make_turning_pool(cfg, 3000) : make_pool(cfg, 6000);
  if (pool.empty()) {
    state.SkipWithError("no cycle asked SLSQP");
    return;
  }
  std::vector<double> ns, cpu;
  ns.reserve(1 << 20);
  cpu.reserve(1 << 20);
  std::size_t i = 0;
  long evaluations = 0, fallbacks = 0, slsqp_calls = 0;
  BlendOutput out;
  for (auto _ : state) {
    const double c0 = thread_cpu_ns();
    const auto t0 = std::chrono::steady_clock::now();
    b.blend(pool[i], out);
    const auto t1 = std::chrono::steady_clock::now();
    const double c1 = thread_cpu_ns();
    benchmark::DoNotOptimize(out);
    if (ns.size() < ns.capacity()) {
      ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
      cpu.push_back(c1 - c0);
    }
    evaluations += out.evaluations;
    fallbacks += out.fallback != Fallback::none;
    slsqp_calls += out.slsqp_called;
    i = (i + 1) % pool.size();
  }
  if (ns.empty()) return;
  std::sort(ns.begin(), ns.end());
  std::sort(cpu.begin(), cpu.end());
  state.counters["p50_us"] = ns[ns.size() / 2] * 1e-3;
  state.counters["p99_us"] = ns[ns.size() * 99 / 100] * 1e-3;
  state.counters["cpu_p50_us"] = cpu[cpu.size() / 2] * 1e-3;
  state.counters["cpu_p99_us"] = cpu[cpu.size() * 99 / 100] * 1e-3;
  state.counters["evals"] = static_cast<double>(evaluations) / static_cast<double>(state.iterations());
  state.counters["fallback_rate"] = static_cast<double>(fallbacks) / static_cast<double>(state.iterations());
  state.counters["slsqp_rate"] = static_cast<double>(slsqp_calls) / static_cast<double>(state.iterations());
}

void BM_BlendExact(benchmark::State& state) {
  BlendConfig cfg;
  cfg.solver = BlendSolver::exact;
  cfg.allow_backward = false;
  run(state, cfg);
}
void BM_BlendExactLateralOff(benchmark::State& state) {
  BlendConfig cfg;
  cfg.allow_backward = false;
  cfg.solver = BlendSolver::exact;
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
// blend.solver = slsqp in the shared controller: the rotation-aware rule on Pepper's shell.
void BM_BlendSlsqpRotationAware(benchmark::State& state) {
  BlendConfig cfg;
  cfg.allow_backward = false;
  cfg.solver = BlendSolver::slsqp;
  cfg.footprint = pepper_shell_polygon();
  run(state, cfg);
}
// The same where NLopt is asked: the NLopt blend's own cost (goal: p99 <= 60 us).
void BM_BlendSlsqpWhereTheRuleBinds(benchmark::State& state) {
  BlendConfig cfg;
  cfg.solver = BlendSolver::slsqp;
  cfg.footprint = pepper_shell_polygon();
  run(state, cfg, true);
}
}  // namespace

BENCHMARK(BM_BlendExact);
BENCHMARK(BM_BlendExactLateralOff);
BENCHMARK(BM_BlendSlsqp);
BENCHMARK(BM_BlendSlsqpRotationAware);
BENCHMARK(BM_BlendSlsqpWhereTheRuleBinds);
