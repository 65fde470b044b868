#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "planning/open_list.hpp"
#include "planning_fixtures.hpp"
#include "walkmate/planning/grid_search.hpp"
#include "walkmate/planning/planning_config.hpp"

namespace walkmate {
namespace {

// Jump point search as it was written first, one cell at a time over GridSearch::traversable():
// the word-at-a-time scans must find the same jump points, so the same path with the same
// expansions. Its scratch is stamped per query, as GridSearch's is (a map has millions of cells).
struct ReferenceScratch {
  std::vector<double> g;
  std::vector<std::int32_t> parent;
  std::vector<std::uint32_t> stamp;
  std::uint32_t query = 0;
};

GridPath cell_by_cell_jump_point_search(const GridSearch& gs, Vec2 start, Vec2 goal, ReferenceScratch& scratch) {
  GridPath out;
  const OccupancyGrid& grid = gs.grid();
  int sc = 0, sr = 0, gc = 0, gr = 0;
  if (!grid.world_to_cell(start, sc, sr) || !grid.world_to_cell(goal, gc, gr)) return out;
  if (!gs.traversable(sc, sr) || !gs.traversable(gc, gr) || gs.component(start) != gs.component(goal)) return out;
  const int w = grid.width();
  const auto open = [&](int c, int r) { return gs.traversable(c, r); };
  const auto octile = [&](int dc, int dr) {
    const double dx = std::abs(dc), dy = std::abs(dr);
    return grid.resolution() * (std::max(dx, dy) + (std::sqrt(2.0) - 1.0) * std::min(dx, dy));
  };
  const auto straight_finds = [&](int c, int r, int dc, int dr) {
    for (;; c += dc, r += dr) {
      if (!open(c, r)) return false;
      if (c == gc && r == gr) return true;
      if (dc != 0) {
        if ((open(c, r - 1) && !open(c - dc, r - 1)) || (open(c, r + 1) && !open(c - dc, r + 1))) return true;
      } else {
        if ((open(c - 1, r) && !open(c - 1, r - dr)) || (open(c + 1, r) && !open(c + 1, r - dr))) return true;
      }
    }
  };
  const auto jump = [&](int c, int r, int dc, int dr, int& jc, int& jr) {
    for (;; c += dc, r += dr) {
      if (!open(c, r)) return false;
      if (c == gc && r == gr) break;
      if (dc != 0 && dr != 0) {
        if (straight_finds(c + dc, r, dc, 0) || straight_finds(c, r + dr, 0, dr)) break;
        if (!open(c + dc, r) || !open(c, r + dr)) return false;
      } else if (dc != 0) {
        if ((open(c, r - 1) && !open(c - dc, r - 1)) || (open(c, r + 1) && !open(c - dc, r + 1))) break;
      } else {
        if ((open(c - 1, r) && !open(c - 1, r - dr)) || (open(c + 1, r) && !open(c + 1, r - dr))) break;
      }
    }
    jc = c, jr = r;
    return true;
  };
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(grid.height());
  if (scratch.stamp.size() != n)
    scratch = {std::vector<double>(n), std::vector<std::int32_t>(n), std::vector<std::uint32_t>(n, 0u), 0u};
  scratch.query += 2;
  const std::uint32_t q = scratch.query - 1, closed = q + 1;  // reached, expanded
  std::vector<double>& g_of = scratch.g;
  std::vector<std::int32_t>& parent = scratch.parent;
  std::vector<std::uint32_t>& stamp = scratch.stamp;
  const auto g = [&](std::size_t k) { return stamp[k] >= q ? g_of[k] : std::numeric_limits<double>::infinity(); };
  const auto index = [w](int c, int r) {
    return static_cast<std::size_t>(r) * static_cast<std::size_t>(w) + static_cast<std::size_t>(c);
  };
  planning_detail::OpenList<double> frontier(256);
  const std::size_t s = index(sc, sr), t = index(gc, gr);
  g_of[s] = 0.0, parent[s] = -1, stamp[s] = q;
  frontier.push(octile(gc - sc, gr - sr), s);
  std::size_t i = 0;
  while (frontier.pop_open(stamp, closed, i)) {
    ++out.expanded;
    if (i == t) break;
    const int c = static_cast<int>(i % static_cast<std::size_t>(w)),
              r = static_cast<int>(i / static_cast<std::size_t>(w));
    std::vector<std::pair<int, int>> dirs;
    if (parent[i] < 0) {
      for (int dc = -1; dc <= 1; ++dc)
        for (int dr = -1; dr <= 1; ++dr)
          if ((dc != 0 || dr != 0) && open(c + dc, r + dr) &&
              (dc == 0 || dr == 0 || (open(c + dc, r) && open(c, r + dr))))
            dirs.emplace_back(dc, dr);
    } else {
      const int pc = parent[i] % w, pr = parent[i] / w;
      const int dc = (c > pc) - (c < pc), dr = (r > pr) - (r < pr);
      if (dc != 0 && dr != 0) {
        const bool along_r = open(c, r + dr), along_c = open(c + dc, r);
        if (along_r) dirs.emplace_back(0, dr);
        if (along_c) dirs.emplace_back(dc, 0);
        if (along_r && along_c) dirs.emplace_back(dc, dr);
      } else if (dc != 0) {
        const bool next = open(c + dc, r), up = open(c, r + 1), down = open(c, r - 1);
        if (next) {
          dirs.emplace_back(dc, 0);
          if (up) dirs.emplace_back(dc, 1);
          if (down) dirs.emplace_back(dc, -1);
        }
        if (up) dirs.emplace_back(0, 1);
        if (down) dirs.emplace_back(0, -1);
      } else {
        const bool next = open(c, r + dr), right = open(c + 1, r), left = open(c - 1, r);
        if (next) {
          dirs.emplace_back(0, dr);
          if (right) dirs.emplace_back(1, dr);
          if (left) dirs.emplace_back(-1, dr);
        }
        if (right) dirs.emplace_back(1, 0);
        if (left) dirs.emplace_back(-1, 0);
      }
    }
    for (const auto& [dc, dr] : dirs) {
      if (dc != 0 && dr != 0 && !(open(c + dc, r) && open(c, r + dr))) continue;
      int jc = 0, jr = 0;
      if (!jump(c + dc, r + dr, dc, dr, jc, jr)) continue;
      const std::size_t j = index(jc, jr);
      if (stamp[j] == closed) continue;
      const double ng = g_of[i] + octile(jc - c, jr - r);
      if (ng + 1e-9 < g(j)) {
        g_of[j] = ng, stamp[j] = q, parent[j] = static_cast<std::int32_t>(i);
        frontier.push(ng + octile(gc - jc, gr - jr), j);
      }
    }
  }
  if (stamp[t] != closed) return out;
  for (std::size_t k = t; k != s; k = static_cast<std::size_t>(parent[k])) {
    const int c = static_cast<int>(k % static_cast<std::size_t>(w)),
              r = static_cast<int>(k / static_cast<std::size_t>(w));
    const int pc = parent[k] % w, pr = parent[k] / w;
    const int dc = (pc > c) - (pc < c), dr = (pr > r) - (pr < r);
    for (int cc = c, rr = r; cc != pc || rr != pr; cc += dc, rr += dr) out.points.push_back(grid.cell_center(cc, rr));
  }
  out.points.push_back(grid.cell_center(sc, sr));
  std::reverse(out.points.begin(), out.points.end());
  out.found = true;
  return out;
}

// Pairs of traversable cells (mostly in one component, every sixth one anywhere).
std::vector<std::pair<Vec2, Vec2>> random_pairs(const GridSearch& gs, int count, unsigned seed) {
  std::vector<Vec2> cells;
  const OccupancyGrid& grid = gs.grid();
  for (int r = 0; r < grid.height(); ++r)
    for (int c = 0; c < grid.width(); ++c)
      if (gs.traversable(c, r)) cells.push_back(grid.cell_center(c, r));
  std::vector<std::pair<Vec2, Vec2>> pairs;
  if (cells.empty()) return pairs;
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, cells.size() - 1);
  for (int k = 0; k < count; ++k) {
    const Vec2 a = cells[pick(rng)];
    Vec2 b = cells[pick(rng)];
    for (int tries = 0; tries < 50 && k % 6 != 0 && gs.component(b) != gs.component(a); ++tries) b = cells[pick(rng)];
    pairs.emplace_back(a, b);
  }
  return pairs;
}

void expect_same_path(const GridPath& jps, const GridPath& ref, int pair) {
  ASSERT_EQ(jps.found, ref.found) << "pair " << pair;
  EXPECT_EQ(jps.expanded, ref.expanded) << "pair " << pair;
  ASSERT_EQ(jps.points.size(), ref.points.size()) << "pair " << pair;
  for (std::size_t i = 0; i < ref.points.size(); ++i)
    ASSERT_EQ(norm(jps.points[i] - ref.points[i]), 0.0) << "pair " << pair << " point " << i;
}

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

TEST_P(JumpPointSearchOnMap, FindsTheSameCellsAsCellByCellScans) {
  const auto m = test::load_map(GetParam());
  const PlanningConfig cfg;
  const GridSearch gs(
      *m.grid, *m.field,
      grid_required_distance(circumscribed_radius(cfg.footprint), cfg.safety_margin, m.grid->resolution()));
  std::vector<std::pair<Vec2, Vec2>> pairs = random_pairs(gs, 100, 19);
  // Goals on the start's row, column or diagonal: the scans meet them inside a word.
  std::mt19937 rng(23);
  std::uniform_int_distribution<int> offset(-150, 150), line(0, 2);
  const double res = m.grid->resolution();
  for (int k = 0; k < 100; ++k) {
    const Vec2 a = pairs[static_cast<std::size_t>(k)].first;
    const int d = offset(rng), kind = line(rng);
    const Vec2 step = kind == 0 ? Vec2{res, 0.0} : kind == 1 ? Vec2{0.0, res} : Vec2{res, res};
    const Vec2 b = m.grid->map_T_grid().transform(m.grid->map_T_grid().inverse_transform(a) + step * d);
    if (gs.traversable(b)) pairs.emplace_back(a, b);
  }
  ReferenceScratch scratch;
  int found = 0;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const GridPath ref = cell_by_cell_jump_point_search(gs, pairs[k].first, pairs[k].second, scratch);
    expect_same_path(gs.jump_point_search(pairs[k].first, pairs[k].second), ref, static_cast<int>(k));
    found += ref.found ? 1 : 0;
  }
  EXPECT_GE(found, 90);  // most pairs have a path (some cross components or walls)
}

INSTANTIATE_TEST_SUITE_P(RealMaps, JumpPointSearchOnMap,
                         ::testing::Values("willow_garage", "intel_lab", "ut_gdc_3ne", "mit_stata_basement",
                                           "aaf_care_home", "g4s_office"));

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

TEST(JumpPointSearch, FindsTheSameCellsAsCellByCellScansAroundLiveObstacles) {
  // set_live() clears and restores cells: the bit lines the scans read must follow.
  const auto m = test::load_map("aaf_care_home");
  const PlanningConfig cfg;
  const double res = m.grid->resolution();
  GridSearch gs(*m.grid, *m.field, grid_required_distance(circumscribed_radius(cfg.footprint), cfg.safety_margin, res));
  const std::vector<std::pair<Vec2, Vec2>> centres = random_pairs(gs, 6, 31);
  ReferenceScratch scratch;
  int blocked_cells = 0;
  for (std::size_t k = 0; k < centres.size(); ++k) {
    // A 0.3 m box of occupied cells at a traversable cell, as its own field.
    const Vec2 centre = centres[k].first;
    OccupancyGrid local(100, 100, res, Pose2{centre.x - 2.5, centre.y - 2.5, 0.0}, Cell::free);
    for (int r = 47; r < 53; ++r)
      for (int c = 47; c < 53; ++c) local.set(c, r, Cell::occupied);
    DistanceField live;
    live.build(local, false, 2.0);
    gs.set_live(nullptr, {1.0, 1.0}, {0.0, 0.0});  // the previous box gone, to count this one's cells
    const std::size_t before = gs.traversable_count();
    gs.set_live(&live, centre - Vec2{1.5, 1.5}, centre + Vec2{1.5, 1.5});
    blocked_cells += static_cast<int>(before - gs.traversable_count());
    ASSERT_FALSE(gs.traversable(centre));
    // Routes from beside the box to anywhere, and past it.
    std::mt19937 rng(static_cast<unsigned>(k));
    std::uniform_real_distribution<double> around(-1.5, 1.5);
    for (int p = 0; p < 40; ++p) {
      const Vec2 a = centre + Vec2{around(rng), around(rng)};
      const Vec2 b = p % 2 == 0 ? centres[(k + 1 + static_cast<std::size_t>(p)) % centres.size()].second
                                : centre + Vec2{around(rng), around(rng)};
      expect_same_path(gs.jump_point_search(a, b), cell_by_cell_jump_point_search(gs, a, b, scratch), p);
    }
  }
  gs.set_live(nullptr, {1.0, 1.0}, {0.0, 0.0});
  EXPECT_GT(blocked_cells, 6 * 100);
  for (std::size_t k = 0; k < centres.size(); ++k) {
    const Vec2 a = centres[k].first, b = centres[(k + 1) % centres.size()].first;
    const GridPath ref = cell_by_cell_jump_point_search(gs, a, b, scratch);
    expect_same_path(gs.jump_point_search(a, b), ref, static_cast<int>(k));
    EXPECT_TRUE(gs.traversable(a));
  }
}

}  // namespace
}  // namespace walkmate
