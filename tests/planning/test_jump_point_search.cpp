#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "planning_fixtures.hpp"
#include "walkmate/planning/grid_search.hpp"
#include "walkmate/planning/planning_config.hpp"

namespace walkmate {
namespace {

// Jump point search against plain A* (the benchmark's reference) on random reachable pairs of
// every real map: same reachability, the optimal length (A* may be up to 0.1 % longer, from its
// inflated tie-breaking heuristic), an 8-connected path on traversable cells, far fewer
// expansions.
class JumpPointSearchOnMap : public ::testing::TestWithParam<const char*> {};

TEST_P(JumpPointSearchOnMap, MatchesAStarLengthWithFewerExpansions) {
  const auto m = test::load_map(GetParam());
  const PlanningConfig cfg;
  const GridSearch gs(*m.grid, *m.field,
                      grid_required_distance(circumscribed_radius(cfg.footprint), cfg.safety_margin, m.grid->resolution()));
  std::vector<Vec2> cells;
  for (int r = 0; r < m.grid->height(); ++r)
    for (int c = 0; c < m.grid->width(); ++c)
      if (gs.traversable(c, r)) cells.push_back(m.grid->cell_center(c, r));
  ASSERT_FALSE(cells.empty());
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::size_t> pick(0, cells.size() - 1);
  std::size_t astar_expanded = 0, jps_expanded = 0;
  int found = 0, unreachable = 0;
  for (int k = 0; k < 60; ++k) {
    // Mostly pairs in one component (the maps have many small ones), some across components.
    const Vec2 a = cells[pick(rng)];
    Vec2 b = cells[pick(rng)];
    for (int tries = 0; tries < 50 && k % 6 != 0 && gs.component(b) != gs.component(a); ++tries) b = cells[pick(rng)];
    const GridPath ref = gs.search(a, b);
    const GridPath jps = gs.jump_point_search(a, b);
    ASSERT_EQ(ref.found, jps.found) << "pair " << k;
    if (!ref.found) {
      ++unreachable;
      continue;
    }
    ++found;
    EXPECT_LE(jps.length, ref.length + 1e-6) << "pair " << k;
    EXPECT_GE(jps.length * 1.001 + 1e-6, ref.length) << "pair " << k;
    ASSERT_GE(jps.points.size(), 1u);
    EXPECT_LT(norm(jps.points.front() - a), 1e-9);
    EXPECT_LT(norm(jps.points.back() - b), 1e-9);
    for (std::size_t i = 1; i < jps.points.size(); ++i)
      ASSERT_LE(norm(jps.points[i] - jps.points[i - 1]), std::sqrt(2.0) * m.grid->resolution() + 1e-9);
    for (const Vec2& p : jps.points) ASSERT_TRUE(gs.traversable(p));
    for (std::size_t i = 1; i < jps.smoothed.size(); ++i) EXPECT_TRUE(gs.line_of_sight(jps.smoothed[i - 1], jps.smoothed[i]));
    astar_expanded += ref.expanded, jps_expanded += jps.expanded;
  }
  EXPECT_GE(found, 40);
  RecordProperty("unreachable", unreachable);
  // Jump points are a small fraction of the cells A* expands.
  EXPECT_LT(jps_expanded * 5, astar_expanded) << "A* " << astar_expanded << " JPS " << jps_expanded;
  RecordProperty("astar_expanded", static_cast<int>(astar_expanded));
  RecordProperty("jps_expanded", static_cast<int>(jps_expanded));
}

INSTANTIATE_TEST_SUITE_P(RealMaps, JumpPointSearchOnMap,
                         ::testing::Values("willow_garage", "intel_lab", "ut_gdc_3ne", "mit_stata_basement", "aaf_care_home",
                                           "g4s_office"));

TEST(JumpPointSearch, NeverCutsACornerAndFindsTheOnlyGap) {
  // A wall with a gap where only the middle cell is traversable (the field is exact at cell
  // vertices, so the gap's side cells read 0): the route must pass it straight, never
  // diagonally between two blocked cells.
  OccupancyGrid grid(40, 40, 0.1, Pose2{}, Cell::free);
  for (int r = 0; r < 40; ++r)
    if (r < 24 || r > 26) grid.set(20, r, Cell::occupied);
  DistanceField field;
  field.build(grid);
  const GridSearch gs(grid, field, 0.08);
  ASSERT_TRUE(gs.traversable(20, 25)) << field.distance(grid.cell_center(20, 25));
  ASSERT_FALSE(gs.traversable(20, 24) || gs.traversable(20, 26));
  ASSERT_TRUE(gs.search(grid.cell_center(5, 5), grid.cell_center(35, 5)).found);
  const GridPath p = gs.jump_point_search(grid.cell_center(5, 5), grid.cell_center(35, 5));
  ASSERT_TRUE(p.found);
  const GridPath ref = gs.search(grid.cell_center(5, 5), grid.cell_center(35, 5));
  EXPECT_NEAR(p.length, ref.length, 1e-3 * ref.length);
  bool through_gap = false;
  for (std::size_t i = 1; i < p.points.size(); ++i) {
    int c0 = 0, r0 = 0, c1 = 0, r1 = 0;
    ASSERT_TRUE(grid.world_to_cell(p.points[i - 1], c0, r0) && grid.world_to_cell(p.points[i], c1, r1));
    if (c0 != c1 && r0 != r1) {  // a diagonal step: both side cells traversable
      EXPECT_TRUE(gs.traversable(c1, r0) && gs.traversable(c0, r1)) << c0 << "," << r0 << " -> " << c1 << "," << r1;
    }
    if (c1 == 20) through_gap = (r1 == 25) || through_gap;
  }
  EXPECT_TRUE(through_gap);
}

}  // namespace
}  // namespace walkmate
