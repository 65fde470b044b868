#include <gtest/gtest.h>

#include <cmath>

#include "planning_fixtures.hpp"
#include "walkmate/planning/grid_search.hpp"
#include "walkmate/planning/planning_config.hpp"

namespace walkmate {

TEST(GridSearch, PathThroughDoorwayIsConnectedAndClear) {
  const auto m = test::load_map("ut_gdc_3ne");
  const PlanningConfig cfg;
  const double required = grid_required_distance(circumscribed_radius(cfg.footprint), cfg.safety_margin, m.grid->resolution());
  const GridSearch gs(*m.grid, *m.field, required);
  int found = 0;
  for (const auto& door : test::load_doors()) {
    const Vec2 a = door.approach.at(0).position(), b = door.approach.at(1).position();
    const GridPath p = gs.search(a, b);
    if (!p.found) continue;
    ++found;
    for (std::size_t i = 1; i < p.points.size(); ++i)
      ASSERT_LE(norm(p.points[i] - p.points[i - 1]), std::sqrt(2.0) * m.grid->resolution() + 1e-9);
    for (const Vec2& q : p.points) ASSERT_GE(m.field->distance(q), required);
    EXPECT_GE(p.length + 1e-9, p.smoothed_length);
    EXPECT_GE(p.smoothed_length + 2.0 * m.grid->resolution(), norm(b - a));
    for (std::size_t i = 1; i < p.smoothed.size(); ++i) EXPECT_TRUE(gs.line_of_sight(p.smoothed[i - 1], p.smoothed[i]));
  }
  // Most annotated doors are passable for Pepper with a 10 cm margin (some approach points sit
  // in clutter or closer to a wall than the grid's threshold).
  EXPECT_GE(found, 12);
}

TEST(GridSearch, UnknownSpaceAndOtherComponentsAreUnreachable) {
  const auto m = test::load_map("intel_lab");
  const PlanningConfig cfg;
  const GridSearch gs(*m.grid, *m.field,
                      grid_required_distance(circumscribed_radius(cfg.footprint), cfg.safety_margin, m.grid->resolution()));
  // The map's corner is unknown fill: not traversable.
  const Vec2 corner = m.grid->cell_center(0, 0);
  EXPECT_FALSE(gs.traversable(corner));
  EXPECT_EQ(gs.component(corner), -1);
  // Two traversable cells in different components have no path.
  Vec2 a{}, b{};
  bool have_a = false, have_b = false;
  for (int r = 0; r < m.grid->height() && !(have_a && have_b); r += 3)
    for (int c = 0; c < m.grid->width() && !(have_a && have_b); c += 3) {
      const Vec2 p = m.grid->cell_center(c, r);
      if (!gs.traversable(p)) continue;
      if (!have_a) a = p, have_a = true;
      else if (gs.component(p) != gs.component(a)) b = p, have_b = true;
    }
  ASSERT_TRUE(have_a && have_b);
  EXPECT_FALSE(gs.search(a, b).found);
  EXPECT_FALSE(gs.search(a, corner).found);
}

}  // namespace walkmate
