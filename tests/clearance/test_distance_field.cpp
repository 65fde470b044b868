// DistanceField against brute force on the real maps: the contract (never over, at most one cell
// under), update_region() equal to a full rebuild, gradient, outside and empty behaviour.
#include <gtest/gtest.h>

#include <random>

#include "clearance/map_fixtures.hpp"
#include "walkmate/clearance/distance_field.hpp"
#include "walkmate/core/error.hpp"

namespace walkmate {
namespace {

void check_contract(const std::string& name, bool unknown_is_obstacle, std::uint32_t seed) {
  const OccupancyGrid g = test::load_map(name);
  const double max_d = 1.5;
  DistanceField f;
  f.build(g, unknown_is_obstacle, max_d);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(0.0, g.width() * g.resolution()), uy(0.0, g.height() * g.resolution());
  int positive = 0;
  double worst_under = 0.0;
  for (int k = 0; k < 4000; ++k) {
    const Vec2 p = g.map_T_grid().transform({ux(rng), uy(rng)});
    const double truth = test::brute_force_distance(g, p, max_d + 2 * g.resolution(), unknown_is_obstacle);
    const double d = f.distance(p);
    ASSERT_LE(d, truth + 1e-9) << name << " p=(" << p.x << ", " << p.y << ")";
    ASSERT_GE(d, std::min(truth, max_d) - g.resolution()) << name << " p=(" << p.x << ", " << p.y << ")";
    worst_under = std::max(worst_under, std::min(truth, max_d) - d);
    positive += d > 0.0;
  }
  EXPECT_GT(positive, 100) << name;  // the samples really cover free space
  // The analysed bound is 0.854 cell; the samples should come close to it but never past it.
  EXPECT_LE(worst_under, 0.86 * g.resolution()) << name;
}

TEST(DistanceField, ContractAgainstBruteForceIntelLab) { check_contract("intel_lab", true, 1); }
TEST(DistanceField, ContractAgainstBruteForceIntelLabUnknownFree) { check_contract("intel_lab", false, 2); }
TEST(DistanceField, ContractAgainstBruteForceRotatedMitStata) { check_contract("mit_stata_basement", true, 3); }
TEST(DistanceField, ContractAgainstBruteForceWillowKnownOnly) { check_contract("willow_garage", false, 4); }
TEST(DistanceField, ContractAgainstBruteForceG4s) { check_contract("g4s_office", true, 5); }

TEST(DistanceField, SingleObstacleCellIsExactAtVerticesAndNearlyBetween) {
  OccupancyGrid g(41, 41, 0.1, Pose2{-2.05, -2.05, 0.0}, Cell::free);
  g.set(20, 20, Cell::occupied);  // the square [-0.05, 0.05]^2
  DistanceField f;
  f.build(g, true, 5.0);
  // On the +x axis the distance is linear (exact up to the margin).
  EXPECT_NEAR(f.distance({0.55, 0.0}), 0.5, f.interpolation_margin() + 1e-9);
  EXPECT_LE(f.distance({0.55, 0.0}), 0.5);
  // Inside the obstacle it is 0, on the diagonal never more than the true corner distance.
  EXPECT_EQ(f.distance({0.0, 0.0}), 0.0);
  const double t = std::hypot(0.3, 0.3);
  EXPECT_LE(f.distance({0.35, 0.35}), t);
  EXPECT_GE(f.distance({0.35, 0.35}), t - 0.1);
  // The grid border counts as an obstacle: halfway between the border and the cell.
  EXPECT_LE(f.distance({-1.05, 0.0}), 1.0);
}

TEST(DistanceField, OutsideAndEmptyAreZero) {
  DistanceField empty;
  EXPECT_EQ(empty.distance({0.0, 0.0}), 0.0);
  const OccupancyGrid g = test::load_map("intel_lab");
  DistanceField f;
  f.build(g);
  EXPECT_EQ(f.distance({-1.0, 3.0}), 0.0);
  EXPECT_EQ(f.distance({3.0, 1e6}), 0.0);
  EXPECT_EQ(f.distance({std::nan(""), 3.0}), 0.0);
}

TEST(DistanceField, GradientMatchesFiniteDifferencesAndPointsAway) {
  const OccupancyGrid g = test::load_map("mit_stata_basement");  // rotated by ~pi
  DistanceField f;
  f.build(g, true, 2.0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(0.0, g.width() * g.resolution()), uy(0.0, g.height() * g.resolution());
  int checked = 0;
  for (int k = 0; k < 20000 && checked < 500; ++k) {
    const Vec2 p = g.map_T_grid().transform({ux(rng), uy(rng)});
    Vec2 grad;
    const double d = f.distance_and_gradient(p, grad);
    if (d < 0.2 || d > 1.5) continue;
    // Finite differences inside one interpolation cell: step small, skip cell-boundary crossings.
    const double h = 1e-5;
    const double fx = (f.distance({p.x + h, p.y}) - f.distance({p.x - h, p.y})) / (2 * h);
    const double fy = (f.distance({p.x, p.y + h}) - f.distance({p.x, p.y - h})) / (2 * h);
    if (std::fabs(fx - grad.x) > 1e-3 || std::fabs(fy - grad.y) > 1e-3) {
      // Only allowed where the kink of a cell boundary lies within h.
      const Vec2 q = g.map_T_grid().inverse_transform(p) / g.resolution();
      const double fracx = q.x - std::floor(q.x), fracy = q.y - std::floor(q.y);
      const double edge = std::min({fracx, 1 - fracx, fracy, 1 - fracy}) * g.resolution();
      EXPECT_LT(edge, 2 * h);
      continue;
    }
    // A distance gradient has norm <= ~1 (interpolated; the Lipschitz bound allows up to sqrt 2).
    EXPECT_LE(norm(grad), std::sqrt(2.0) + 1e-9);
    // A small step along the gradient increases clearance to first order (a longer step may
    // cross a ridge of the medial axis, where the distance legitimately falls again).
    const Vec2 step = normalized(grad) * 1e-4;
    EXPECT_NEAR(f.distance(p + step) - d, norm(grad) * 1e-4, 1e-6) << p.x << " " << p.y;
    ++checked;
  }
  EXPECT_EQ(checked, 500);
}

TEST(DistanceField, UpdateRegionEqualsFullRebuild) {
  OccupancyGrid g = test::load_map("g4s_office");
  DistanceField incremental;
  incremental.build(g, true, 1.0);
  // A person-sized blob appears in free space, and a strip of wall disappears.
  std::mt19937 rng(11);
  for (int round = 0; round < 5; ++round) {
    int c = 0, r = 0;
    do {
      c = std::uniform_int_distribution<int>(10, g.width() - 11)(rng);
      r = std::uniform_int_distribution<int>(10, g.height() - 11)(rng);
    } while (g.at(c, r) != Cell::free);
    const Cell fill = round % 2 ? Cell::free : Cell::occupied;
    for (int dr = -4; dr <= 4; ++dr)
      for (int dc = -4; dc <= 4; ++dc) g.set(c + dc, r + dr, fill);
    const Vec2 lo = g.cell_center(c - 4, r - 4), hi = g.cell_center(c + 4, r + 4);
    incremental.update_region(g, lo, hi);
    DistanceField full;
    full.build(g, true, 1.0);
    for (int j = 0; j <= g.height(); ++j)
      for (int i = 0; i <= g.width(); ++i)
        ASSERT_EQ(incremental.vertex_distance(i, j), full.vertex_distance(i, j)) << round << " " << i << " " << j;
  }
}

TEST(DistanceField, BadArgumentsThrowInputError) {
  DistanceField f;
  EXPECT_THROW(f.build(OccupancyGrid{}), InputError);
  const OccupancyGrid g = test::load_map("intel_lab");
  EXPECT_THROW(f.build(g, true, -1.0), InputError);
  EXPECT_THROW(f.update_region(g, {0, 0}, {1, 1}), InputError);
}

}  // namespace
}  // namespace walkmate
