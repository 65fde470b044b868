// The planner's grid routes (issue 19: jump point search was a quarter of a pushed walk's
// time): one jump point search per iteration over fixed random pairs of traversable cells on
// the care home map (1101 x 2853 cells) and the Intel lab (579 x 581), with the planner's
// required distance, and A* on the same pairs for scale. expanded = cells popped per query.
#include <benchmark/benchmark.h>

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "walkmate/clearance/distance_field.hpp"
#include "walkmate/planning/grid_search.hpp"
#include "walkmate/planning/planning_config.hpp"

namespace {

using namespace walkmate;

struct MapQueries {
  OccupancyGrid grid;
  DistanceField field;
  std::unique_ptr<GridSearch> search;
  std::vector<std::pair<Vec2, Vec2>> pairs;  // in one component
  explicit MapQueries(const std::string& name)
      : grid(load_map_server(std::string(WALKMATE_MAPS_DIR) + "/" + name + ".yaml")) {
    field.build(grid);
    const PlanningConfig cfg;
    search = std::make_unique<GridSearch>(
        grid, field, grid_required_distance(circumscribed_radius(cfg.footprint), cfg.safety_margin, grid.resolution()));
    std::vector<Vec2> cells;
    for (int r = 0; r < grid.height(); ++r)
      for (int c = 0; c < grid.width(); ++c)
        if (search->traversable(c, r)) cells.push_back(grid.cell_center(c, r));
    std::mt19937 rng(2026);
    std::uniform_int_distribution<std::size_t> pick(0, cells.size() - 1);
    while (pairs.size() < 64) {
      const Vec2 a = cells[pick(rng)], b = cells[pick(rng)];
      if (search->component(a) == search->component(b)) pairs.emplace_back(a, b);
    }
  }
};

const MapQueries& care_home() {
  static const MapQueries m("aaf_care_home");
  return m;
}
const MapQueries& intel_lab() {
  static const MapQueries m("intel_lab");
  return m;
}

template <class Query>
void queries(benchmark::State& state, const MapQueries& m, Query query) {
  std::size_t k = 0;
  double expanded = 0.0;
  for (auto _ : state) {
    const auto& [a, b] = m.pairs[k++ % m.pairs.size()];
    const GridPath p = query(*m.search, a, b);
    expanded += static_cast<double>(p.expanded);
    benchmark::DoNotOptimize(p.length);
  }
  state.counters["expanded"] = benchmark::Counter(expanded, benchmark::Counter::kAvgIterations);
}

void BM_JumpPointSearchCareHome(benchmark::State& state) {
  queries(state, care_home(), [](const GridSearch& s, Vec2 a, Vec2 b) { return s.jump_point_search(a, b); });
}
void BM_JumpPointSearchIntelLab(benchmark::State& state) {
  queries(state, intel_lab(), [](const GridSearch& s, Vec2 a, Vec2 b) { return s.jump_point_search(a, b); });
}
void BM_AStarCareHome(benchmark::State& state) {
  queries(state, care_home(), [](const GridSearch& s, Vec2 a, Vec2 b) { return s.search(a, b); });
}

}  // namespace

BENCHMARK(BM_JumpPointSearchCareHome)->Unit(benchmark::kMicrosecond)->Iterations(640);
BENCHMARK(BM_JumpPointSearchIntelLab)->Unit(benchmark::kMicrosecond)->Iterations(640);
BENCHMARK(BM_AStarCareHome)->Unit(benchmark::kMicrosecond)->Iterations(64);
