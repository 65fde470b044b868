// walkmate-bench-planning: the corridor planner over the six real maps (issue 8).
//
// Per map: seeded start/goal pairs drawn from the cells where the footprint's circumscribed
// disc keeps the safety margin, kept only when the grid search (A*, same field, same margin)
// connects them, at straight-line distances of a replanning horizon (default 2-20 m: the next
// route points or the look-ahead). Each pair is planned by PathPlanner with its hard budget; the
// figures are success rate, planning time p50/p90/max, path length over the grid's any-angle
// reference (A* path string-pulled over the same cells) and the minimum clearance of every path.
// Goals: success >= 99 %, p90 <= 10 ms, length within 10 %, clearance >= the margin.
//
// Default run: 100 pairs per map (CI, well under a minute). --full: 500 pairs per map.
// --log-dir writes one OMPL benchmark log per map (ompl_benchmark_statistics.py -> Planner Arena).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "ompl_log.hpp"
#include "walkmate/clearance/distance_field.hpp"
#include "walkmate/map/occupancy_grid.hpp"
#include "walkmate/planning/grid_search.hpp"
#include "walkmate/planning/path_planner.hpp"

namespace {

using namespace walkmate;

struct Pair {
  Pose2 start, goal;
  double reference = 0.0;  // any-angle grid length (m)
};

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size()))) - 1);
  return v[i];
}

std::vector<Pair> draw_pairs(const GridSearch& gs, std::size_t count, double min_d, double max_d, std::mt19937& rng) {
  const OccupancyGrid& g = gs.grid();
  std::vector<std::pair<int, int>> cells;
  cells.reserve(gs.traversable_count());
  for (int r = 0; r < g.height(); ++r)
    for (int c = 0; c < g.width(); ++c)
      if (gs.traversable(c, r)) cells.emplace_back(c, r);
  std::vector<Pair> pairs;
  if (cells.empty()) return pairs;
  std::uniform_int_distribution<std::size_t> pick(0, cells.size() - 1);
  std::uniform_real_distribution<double> yaw(-kPi, kPi);
  for (std::size_t attempt = 0; pairs.size() < count && attempt < count * 200; ++attempt) {
    const auto [sc, sr] = cells[pick(rng)];
    const auto [gc, gr] = cells[pick(rng)];
    const Vec2 a = g.cell_center(sc, sr), b = g.cell_center(gc, gr);
    const double d = norm(b - a);
    if (d < min_d || d > max_d || gs.component(a) != gs.component(b) || gs.component(a) < 0) continue;
    const GridPath p = gs.search(a, b);
    if (!p.found) continue;
    pairs.push_back({{a.x, a.y, yaw(rng)}, {b.x, b.y, yaw(rng)}, p.smoothed_length});
  }
  return pairs;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"walkmate planning benchmark over the real maps"};
  app.set_version_flag("--version", "walkmate-bench-planning " WALKMATE_VERSION, "print the version and exit");
  bool full = false;
  std::size_t pairs_per_map = 0;
  unsigned int seed = 1;
  double min_d = 2.0, max_d = 20.0, budget = 0.010, range = PlanningConfig{}.planner_range,
         clearance_weight = PlanningConfig{}.clearance_weight;
  bool no_fallback = false, coarse = false, sampled_footprint = false, ignore_time = false, verbose = false;
  std::string planner_name = "rrt_connect", log_dir, maps_dir = WALKMATE_MAPS_DIR;
  std::vector<std::string> maps = {"willow_garage", "intel_lab", "ut_gdc_3ne", "mit_stata_basement", "aaf_care_home", "g4s_office"};
  app.add_flag("--full", full, "500 pairs per map instead of 100");
  app.add_option("--pairs", pairs_per_map, "pairs per map (overrides --full)");
  app.add_option("--seed", seed, "seed of the pair sampler and of OMPL");
  app.add_option("--min-distance", min_d, "minimum straight-line start-goal distance (m)");
  app.add_option("--max-distance", max_d, "maximum straight-line start-goal distance (m)");
  app.add_option("--budget", budget, "planning time budget (s)");
  app.add_option("--planner", planner_name, "rrt_connect | informed_rrt_star")->check(CLI::IsMember({"rrt_connect", "informed_rrt_star"}));
  app.add_option("--range", range, "planner range (m), 0 = OMPL's default");
  app.add_option("--clearance-weight", clearance_weight, "weight of the clearance term");
  app.add_flag("--no-grid", no_fallback, "disable the full-resolution grid routes (sampling planner only after the coarse grid)");
  app.add_flag("--coarse", coarse, "enable the coarse-grid warm start");
  app.add_flag("--sampled-footprint", sampled_footprint, "band check by field samples instead of the exact FootprintClearance");
  app.add_flag("--ignore-time", ignore_time, "judge success, length and clearance only (CI on a shared machine)");
  app.add_flag("--verbose", verbose, "one line per failed or slow pair");
  app.add_option("--log-dir", log_dir, "write OMPL benchmark logs (one per map) here");
  app.add_option("--maps-dir", maps_dir, "folder of the map_server maps");
  app.add_option("--maps", maps, "map names");
  CLI11_PARSE(app, argc, argv);
  if (pairs_per_map == 0) pairs_per_map = full ? 500 : 100;

  PlanningConfig cfg;
  cfg.time_budget = budget;
  cfg.planner_range = range;
  cfg.clearance_weight = clearance_weight;
  cfg.grid_routes = !no_fallback;
  cfg.warm_start = coarse;
  cfg.exact_footprint = !sampled_footprint;
  cfg.seed = seed;
  cfg.planner = planner_name == "informed_rrt_star" ? PlannerKind::informed_rrt_star : PlannerKind::rrt_connect;
  
  std::mt19937 rng(seed);
  bool all_pass = true;
  std::printf("%-20s %5s %8s %8s %8s %8s %8s %8s %8s %9s %6s\n", "map", "pairs", "success", "sampling", "p50_ms",
              "p90_ms", "max_ms", "len_p50", "len_p90", "in_10pct", "min_c");
  for (const std::string& name : maps) {
    const auto t_map = std::chrono::steady_clock::now();
    auto grid = std::make_shared<OccupancyGrid>(load_map_server(maps_dir + "/" + name + ".yaml"));
    auto field = std::make_shared<DistanceField>();
    field->build(*grid);
    // The reference grid: same field, same margin, same cell rule as the planner's fallback.
    GridSearch gs(*grid, *field, grid_required_distance(circumscribed_radius(cfg.footprint), cfg.safety_margin, grid->resolution()));
    const std::vector<Pair> pairs = draw_pairs(gs, pairs_per_map, min_d, max_d, rng);
    PathPlanner planner;
    planner.configure(cfg);
    planner.set_map(grid, field);
    std::vector<double> times, ratios;
    std::size_t ok = 0, ompl_ok = 0, within = 0;
    double min_clearance = 1e9;
    bench::PlannerRuns runs{"walkmate_" + planner_name, {}};
    for (const Pair& p : pairs) {
      const PlannedPath r = planner.plan(p.start, p.goal);
      times.push_back(r.planning_time);
      if (verbose && (r.status != Status::ok || r.planning_time > budget))
        std::fprintf(stderr, "  %s (%.2f %.2f) -> (%.2f %.2f) ref %.2f m: %s %s solve %.2f ms total %.2f ms len %.2f\n",
                     name.c_str(), p.start.x, p.start.y, p.goal.x, p.goal.y, p.reference, to_string(r.status), to_string(r.source),
                     1e3 * r.solve_time, 1e3 * r.planning_time, r.length);
      bench::RunProperties run;
      run["time REAL"] = std::to_string(r.planning_time);
      run["solved BOOLEAN"] = r.status == Status::ok ? "1" : "0";
      // OMPL's PlannerStatus numbering (the log's "status" enum): exact solution 6, invalid
      // start 1, invalid goal 2, timeout 4 (no path within the budget).
      run["status ENUM"] = r.status == Status::ok                      ? "6"
                           : r.start_invalid                           ? "1"
                           : r.status == Status::planning_goal_invalid ? "2"
                                                                       : "4";
      run["source INTEGER"] = std::to_string(static_cast<int>(r.source));
      run["reference length REAL"] = std::to_string(p.reference);
      if (r.status == Status::ok) {
        ++ok;
        if (r.source == PathSource::sampling) ++ompl_ok;
        const double ratio = r.length / std::max(1e-9, p.reference);
        ratios.push_back(ratio);
        if (ratio <= 1.10) ++within;
        min_clearance = std::min(min_clearance, r.min_clearance);
        run["length REAL"] = std::to_string(r.length);
        run["length ratio REAL"] = std::to_string(ratio);
        run["clearance REAL"] = std::to_string(r.min_clearance);
        run["approximate solution BOOLEAN"] = "0";
        run["correct solution BOOLEAN"] = r.min_clearance >= cfg.safety_margin - 1e-9 ? "1" : "0";
      }
      runs.runs.push_back(run);
    }
    const double n = static_cast<double>(std::max<std::size_t>(1, pairs.size()));
    const double success = static_cast<double>(ok) / n;
    const double p90 = percentile(times, 0.9);
    const double len90 = percentile(ratios, 0.9);
    const bool pass = pairs.size() >= std::min<std::size_t>(pairs_per_map, 50) && success >= 0.99 && (ignore_time || p90 <= 0.010) &&
                      static_cast<double>(within) >= 0.99 * static_cast<double>(ok) && min_clearance >= cfg.safety_margin - 1e-9;
    all_pass = all_pass && pass;
    std::printf("%-20s %5zu %7.1f%% %7.1f%% %8.2f %8.2f %8.2f %8.3f %8.3f %8.1f%% %6.3f %s\n", name.c_str(), pairs.size(),
                100.0 * success, 100.0 * static_cast<double>(ompl_ok) / n, 1e3 * percentile(times, 0.5), 1e3 * p90,
                1e3 * percentile(times, 1.0), percentile(ratios, 0.5), len90,
                100.0 * static_cast<double>(within) / static_cast<double>(std::max<std::size_t>(1, ok)), min_clearance,
                pass ? "PASS" : "FAIL");
    if (!log_dir.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(log_dir, ec);  // a missing folder is made, as for --out
      const double dur = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_map).count();
      if (!bench::write_ompl_log(log_dir + "/planning_" + name + ".log", name, budget, seed, {runs}, dur))
        std::fprintf(stderr, "cannot write %s/planning_%s.log\n", log_dir.c_str(), name.c_str());
    }
  }
  return all_pass ? 0 : 1;
}
