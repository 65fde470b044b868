// Clearance queries side by side on the same poses over the Intel lab map (real SLAM map,
// 579 x 581 cells at 0.05 m, unknown = obstacle): raw FCL (fcl::Convex prism vs a pruned
// fcl::OcTree of the height band), the step's FCL clearance (the distance field's candidates,
// FCL's GJK per candidate) and the analytic closed form on the same candidates, plus the field
// lookup, the contact test and the swept query.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "clearance/cell_queries.hpp"
#include "reference/fcl_octree_reference.hpp"
#include "walkmate/clearance/footprint_clearance.hpp"
#include "walkmate/clearance/local_clearance_map.hpp"

namespace {

using namespace walkmate;

struct Setup {
  OccupancyGrid grid = load_map_server(std::string(WALKMATE_MAPS_DIR) + "/intel_lab.yaml");
  Footprint footprint;
  FootprintClearance ours;
  clearance_detail::FclOctreeReference fcl;
  std::vector<Pose2> poses;   // in free cells, any heading: what the 50 Hz step sees
  std::vector<Vec2> points;   // field lookups
  std::vector<std::uint8_t> mask;  // the grid's obstacle cells, for the FCL narrow phase
  std::unique_ptr<clearance_detail::FclNarrowPhase> narrow;
  explicit Setup(bool unknown_is_obstacle = true) {
    ClearanceConfig cfg;
    cfg.unknown_is_obstacle = unknown_is_obstacle;
    ours.configure(grid, footprint, cfg);
    for (int r = 0; r < grid.height(); ++r)
      for (int c = 0; c < grid.width(); ++c) mask.push_back(ours.is_obstacle(c, r) ? 1 : 0);
    narrow = std::make_unique<clearance_detail::FclNarrowPhase>(footprint, grid.resolution(),
                                                                 cfg.query_range_m + grid.resolution(), false);
    clearance_detail::OctreeBuildOptions o;
    o.vertical_pad_m = 0.0;  // just the band: the usual octree of the base's height
    o.unknown_is_obstacle = unknown_is_obstacle;
    fcl.build(grid, footprint, o);
    std::mt19937 rng(2026);
    std::uniform_real_distribution<double> ux(0.5, grid.width() * grid.resolution() - 0.5);
    std::uniform_real_distribution<double> uy(0.5, grid.height() * grid.resolution() - 0.5), yaw(-kPi, kPi);
    while (poses.size() < 512) {
      const Vec2 p = grid.map_T_grid().transform({ux(rng), uy(rng)});
      if (grid.at_world(p) == Cell::free) poses.push_back({p.x, p.y, yaw(rng)});
    }
    while (points.size() < 4096) points.push_back(grid.map_T_grid().transform({ux(rng), uy(rng)}));
  }
};

const Setup& setup() {
  static const Setup s;
  return s;
}

// The step's FCL clearance over the prior's cells (what LocalClearanceMap runs over its window).
ClearanceResult fcl_clearance(const Setup& s, const Pose2& p, clearance_detail::NarrowPhaseCounts* counts = nullptr) {
  const clearance_detail::CellMask m{s.mask.data(), s.grid.width(), s.grid.height(), s.grid.resolution(), s.grid.map_T_grid()};
  return clearance_detail::query_clearance_fcl(m, s.ours.field(), s.footprint, *s.narrow, p, s.ours.config().query_range_m, counts);
}
// Only occupied cells as obstacles (unknown free): far fewer octree boxes, FCL's best case.
const Setup& setup_known_only() {
  static const Setup s(false);
  return s;
}

void BM_RawFclOctreeDistance(benchmark::State& state) {
  const Setup& s = setup();
  std::size_t i = 0;
  for (auto _ : state) {
    const Pose2& p = s.poses[i++ % s.poses.size()];
    const fcl::CollisionObjectd robot = s.fcl.robot_object(p);
    fcl::DistanceRequestd request(true, true);
    fcl::DistanceResultd result;
    fcl::distance(&robot, &s.fcl.tree_object(), request, result);
    benchmark::DoNotOptimize(result.min_distance);
  }
}
BENCHMARK(BM_RawFclOctreeDistance)->Unit(benchmark::kMicrosecond);

void BM_WalkmateExactClearance(benchmark::State& state) {
  const Setup& s = setup();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s.ours.clearance(s.poses[i++ % s.poses.size()]));
  }
}
BENCHMARK(BM_WalkmateExactClearance)->Unit(benchmark::kMicrosecond);

void BM_FclClearance(benchmark::State& state) {
  const Setup& s = setup();
  std::size_t i = 0;
  clearance_detail::NarrowPhaseCounts counts;
  for (auto _ : state) benchmark::DoNotOptimize(fcl_clearance(s, s.poses[i++ % s.poses.size()], &counts));
  state.counters["fcl_pairs_per_query"] = static_cast<double>(counts.fcl_calls) / static_cast<double>(i);
  state.counters["contact_depths_per_query"] = static_cast<double>(counts.analytic_depths) / static_cast<double>(i);
}
BENCHMARK(BM_FclClearance)->Unit(benchmark::kMicrosecond);

// One prism-cell pair: the narrow phase's GJK (libccd objects on the stack) against
// fcl::distance() on CollisionObjects (which news libccd's objects and a vector per support call).
void BM_FclPair_NarrowPhase(benchmark::State& state) {
  const Setup& s = setup();
  const clearance_detail::Box cell{0.0, 0.0, 0.05, 0.05};
  clearance_detail::PairResult pr;
  std::size_t i = 0;
  for (auto _ : state) {
    const double a = 0.37 * static_cast<double>(i++);
    benchmark::DoNotOptimize(s.narrow->pair(Pose2{0.5 * std::cos(a), 0.5 * std::sin(a), a}, cell, pr));
  }
}
BENCHMARK(BM_FclPair_NarrowPhase);

void BM_FclPair_FclDistance(benchmark::State& state) {
  const Setup& s = setup();
  const auto prism = clearance_detail::make_prism(s.footprint);
  fcl::Transform3d tf_cell = fcl::Transform3d::Identity();
  tf_cell.translation() = Eigen::Vector3d(0.025, 0.025, 0.5 * (s.footprint.z_min() + s.footprint.z_max()));
  const fcl::CollisionObjectd cell(std::make_shared<fcl::Boxd>(0.05, 0.05, 2.0 * s.narrow->column_half_height()), tf_cell);
  fcl::CollisionObjectd robot(prism, fcl::Transform3d::Identity());
  fcl::DistanceRequestd request(true, true);
  std::size_t i = 0;
  for (auto _ : state) {
    const double a = 0.37 * static_cast<double>(i++);
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    tf.linear() = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    tf.translation() = Eigen::Vector3d(0.5 * std::cos(a), 0.5 * std::sin(a), 0.0);
    robot.setTransform(tf);
    fcl::DistanceResultd result;
    fcl::distance(&robot, &cell, request, result);
    benchmark::DoNotOptimize(result.min_distance);
  }
}
BENCHMARK(BM_FclPair_FclDistance);

void BM_RawFclOctreeCollide(benchmark::State& state) {
  const Setup& s = setup();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s.fcl.collide(s.poses[i++ % s.poses.size()]));
  }
}
BENCHMARK(BM_RawFclOctreeCollide)->Unit(benchmark::kMicrosecond);

void BM_WalkmateCollisionCheck(benchmark::State& state) {
  const Setup& s = setup();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s.ours.in_collision(s.poses[i++ % s.poses.size()]));
  }
}
BENCHMARK(BM_WalkmateCollisionCheck)->Unit(benchmark::kMicrosecond);

void BM_FieldDistanceAndGradient(benchmark::State& state) {
  const Setup& s = setup();
  std::size_t i = 0;
  Vec2 g;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s.ours.field().distance_and_gradient(s.points[i++ & 4095], g));
    benchmark::DoNotOptimize(g);
  }
}
BENCHMARK(BM_FieldDistanceAndGradient);

void BM_WalkmateSweep1m(benchmark::State& state) {
  const Setup& s = setup();
  std::size_t i = 0;
  for (auto _ : state) {
    const Pose2& p = s.poses[i % s.poses.size()];
    const double a = 0.7 * static_cast<double>(i++);
    benchmark::DoNotOptimize(s.ours.sweep(p, {std::cos(a), std::sin(a)}, DirectionFrame::base, 1.0));
  }
}
BENCHMARK(BM_WalkmateSweep1m)->Unit(benchmark::kMicrosecond);

void BM_DistanceFieldBuildIntelLab(benchmark::State& state) {
  const Setup& s = setup();
  DistanceField f;
  for (auto _ : state) {
    f.build(s.grid, true, 3.0);
    benchmark::DoNotOptimize(f.distance({1.0, 1.0}));
  }
}
BENCHMARK(BM_DistanceFieldBuildIntelLab)->Unit(benchmark::kMillisecond);

// The largest map (1101 x 2853 cells), as the planner builds it once per map.
void BM_DistanceFieldBuildAafCareHome(benchmark::State& state) {
  static const OccupancyGrid g = load_map_server(std::string(WALKMATE_MAPS_DIR) + "/aaf_care_home.yaml");
  DistanceField f;
  for (auto _ : state) {
    f.build(g, true, 3.0);
    benchmark::DoNotOptimize(f.distance({1.0, 1.0}));
  }
}
BENCHMARK(BM_DistanceFieldBuildAafCareHome)->Unit(benchmark::kMillisecond);

// A person-sized change (0.5 x 0.5 m) with the field saturating at 3 m.
void BM_DistanceFieldUpdateRegion(benchmark::State& state) {
  const Setup& s = setup();
  DistanceField f;
  f.build(s.grid, true, 3.0);
  const Vec2 c = s.poses[0].position();
  for (auto _ : state) {
    f.update_region(s.grid, c - Vec2{0.25, 0.25}, c + Vec2{0.25, 0.25});
    benchmark::DoNotOptimize(f.distance(c));
  }
}
BENCHMARK(BM_DistanceFieldUpdateRegion)->Unit(benchmark::kMillisecond);

// One iteration's per-query times -> its median and 99th percentile (us is reordered).
void medians_and_p99s(std::vector<double>& us, std::vector<double>& medians, std::vector<double>& p99s) {
  std::sort(us.begin(), us.end());
  medians.push_back(us[us.size() / 2]);
  p99s.push_back(us[us.size() * 99 / 100]);
}

// The counters: the median over the iterations of each one's median and 99th percentile.
void report_median_and_p99(benchmark::State& state, std::vector<double>& medians, std::vector<double>& p99s) {
  std::sort(medians.begin(), medians.end());
  std::sort(p99s.begin(), p99s.end());
  state.counters["median_us"] = medians[medians.size() / 2];
  state.counters["p99_us"] = p99s[p99s.size() / 2];
}

// Per-pose timing over the whole pose set (one iteration = all 512 poses, each timed alone):
// the counters give the median and the 99th percentile of a single query in microseconds.
template <class Query>
void per_pose_stats(benchmark::State& state, Query&& query) {
  const Setup& s = setup();
  std::vector<double> us(s.poses.size());
  std::vector<double> medians, p99s;
  for (auto _ : state) {
    for (std::size_t i = 0; i < s.poses.size(); ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      query(s.poses[i]);
      us[i] = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    }
    medians_and_p99s(us, medians, p99s);
  }
  report_median_and_p99(state, medians, p99s);
}

void BM_PerPose_RawFclOctreeDistance(benchmark::State& state) {
  const Setup& s = setup();
  per_pose_stats(state, [&](const Pose2& p) {
    const fcl::CollisionObjectd robot = s.fcl.robot_object(p);
    fcl::DistanceRequestd request(true, true);
    fcl::DistanceResultd result;
    fcl::distance(&robot, &s.fcl.tree_object(), request, result);
    benchmark::DoNotOptimize(result.min_distance);
  });
}
BENCHMARK(BM_PerPose_RawFclOctreeDistance)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_PerPose_WalkmateExactClearance(benchmark::State& state) {
  const Setup& s = setup();
  per_pose_stats(state, [&](const Pose2& p) { benchmark::DoNotOptimize(s.ours.clearance(p)); });
}
BENCHMARK(BM_PerPose_WalkmateExactClearance)->Unit(benchmark::kMillisecond)->Iterations(20);

void BM_PerPose_FclClearance(benchmark::State& state) {
  const Setup& s = setup();
  per_pose_stats(state, [&](const Pose2& p) { benchmark::DoNotOptimize(fcl_clearance(s, p)); });
}
BENCHMARK(BM_PerPose_FclClearance)->Unit(benchmark::kMillisecond)->Iterations(20);

void BM_KnownOnly_RawFclOctreeDistance(benchmark::State& state) {
  const Setup& s = setup_known_only();
  std::size_t i = 0;
  for (auto _ : state) {
    const fcl::CollisionObjectd robot = s.fcl.robot_object(s.poses[i++ % s.poses.size()]);
    fcl::DistanceRequestd request(true, true);
    fcl::DistanceResultd result;
    fcl::distance(&robot, &s.fcl.tree_object(), request, result);
    benchmark::DoNotOptimize(result.min_distance);
  }
}
BENCHMARK(BM_KnownOnly_RawFclOctreeDistance)->Unit(benchmark::kMicrosecond);

void BM_KnownOnly_WalkmateExactClearance(benchmark::State& state) {
  const Setup& s = setup_known_only();
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(s.ours.clearance(s.poses[i++ % s.poses.size()]));
}
BENCHMARK(BM_KnownOnly_WalkmateExactClearance)->Unit(benchmark::kMicrosecond);

// The live window over the Intel lab: 6 x 6 m at 0.05 m, three lasers (15 beams, new frame
// every cycle: the worst case, the real ones come at 6.66 Hz) and the front sonar.
struct LiveSetup {
  LocalClearanceMap local;
  std::vector<Pose2> poses;
  std::vector<SensorFrame> frames;
  explicit LiveSetup(ClearanceSolver solver = ClearanceSolver::fcl) {
    const Setup& s = setup();
    const SensorLayout layout = pepper_sensor_layout();
    LocalClearanceConfig cfg;
    cfg.clearance_solver = solver;
    local.configure(cfg, s.footprint, layout, &s.grid);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> range(0.2f, 3.5f);
    for (std::size_t k = 0; k < 256; ++k) {
      poses.push_back(s.poses[k]);
      SensorFrame f;
      for (std::size_t i = 0; i < layout.lasers.size(); ++i) {
        f.lasers[i].value.beam_count = layout.lasers[i].beam_count;
        for (int b = 0; b < layout.lasers[i].beam_count; ++b) f.lasers[i].value.ranges[static_cast<std::size_t>(b)] = range(rng);
      }
      f.sonars[0].value.range = range(rng);
      frames.push_back(f);
    }
  }
};

void BM_LocalClearanceMapUpdate(benchmark::State& state) {
  static LiveSetup live;
  std::size_t k = 0;
  double t = 0.0;
  for (auto _ : state) {
    SensorFrame& f = live.frames[k % live.frames.size()];
    t += 0.02;
    for (auto& l : f.lasers) l.stamp = t;
    f.sonars[0].stamp = t;
    benchmark::DoNotOptimize(live.local.update(t, live.poses[k++ % live.poses.size()], f));
  }
}
BENCHMARK(BM_LocalClearanceMapUpdate)->Unit(benchmark::kMicrosecond);

void BM_LocalClearanceMapCycle(benchmark::State& state) {
  static LiveSetup live;
  std::size_t k = 0;
  double t = 0.0;
  for (auto _ : state) {
    SensorFrame& f = live.frames[k % live.frames.size()];
    const Pose2& p = live.poses[k++ % live.poses.size()];
    t += 0.02;
    for (auto& l : f.lasers) l.stamp = t;
    f.sonars[0].stamp = t;
    benchmark::DoNotOptimize(live.local.update(t, p, f));
    benchmark::DoNotOptimize(live.local.clearance(p));
    benchmark::DoNotOptimize(live.local.sweep(p, {1.0, 0.0}, DirectionFrame::base, 1.0));
    Vec2 g;
    benchmark::DoNotOptimize(live.local.distance_and_gradient(p.position(), g));
  }
}
BENCHMARK(BM_LocalClearanceMapCycle)->Unit(benchmark::kMicrosecond);

// The step's query on the live window (prior plus the random laser hits, updated per pose),
// each clearance() timed alone: median and p99 over 256 poses, per solver.
void per_pose_live(benchmark::State& state, ClearanceSolver solver) {
  LiveSetup live(solver);
  std::vector<double> us(live.poses.size());
  std::vector<double> medians, p99s;
  double t = 0.0;
  for (auto _ : state) {
    for (std::size_t k = 0; k < live.poses.size(); ++k) {
      SensorFrame& f = live.frames[k];
      t += 0.02;
      for (auto& l : f.lasers) l.stamp = t;
      f.sonars[0].stamp = t;
      live.local.update(t, live.poses[k], f);
      const auto t0 = std::chrono::steady_clock::now();
      benchmark::DoNotOptimize(live.local.clearance(live.poses[k]));
      us[k] = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    }
    medians_and_p99s(us, medians, p99s);
  }
  report_median_and_p99(state, medians, p99s);
}
void BM_PerPose_LiveWindowClearance_Fcl(benchmark::State& state) { per_pose_live(state, ClearanceSolver::fcl); }
BENCHMARK(BM_PerPose_LiveWindowClearance_Fcl)->Unit(benchmark::kMillisecond)->Iterations(20);
void BM_PerPose_LiveWindowClearance_FclEpa(benchmark::State& state) { per_pose_live(state, ClearanceSolver::fcl_epa); }
BENCHMARK(BM_PerPose_LiveWindowClearance_FclEpa)->Unit(benchmark::kMillisecond)->Iterations(20);
void BM_PerPose_LiveWindowClearance_Analytic(benchmark::State& state) { per_pose_live(state, ClearanceSolver::analytic); }
BENCHMARK(BM_PerPose_LiveWindowClearance_Analytic)->Unit(benchmark::kMillisecond)->Iterations(20);

}  // namespace
