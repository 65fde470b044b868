// World truth geometry against hand-computed cases, and ray casts on a real map.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "walkmate/map/occupancy_grid.hpp"
#include "walkmate/sim/polygon.hpp"
#include "walkmate/sim/world.hpp"

using namespace walkmate;
using namespace walkmate::sim;

namespace {
// 10 m x 10 m of free floor at 0.1 m, one occupied cell [5.0, 5.1] x [5.0, 5.1].
OccupancyGrid floor_with_one_cell() {
  OccupancyGrid g(100, 100, 0.1, Pose2{0, 0, 0}, Cell::free);
  g.set(50, 50, Cell::occupied);
  return g;
}
Polygon footprint_at(const Pose2& p) {
  Polygon out;
  transform_polygon(pepper_shell_footprint(), p, out);
  return out;
}
}  // namespace

TEST(SimPolygon, PointAndPolygonDistancesByHand) {
  const Polygon sq = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_DOUBLE_EQ(point_polygon_distance(sq, {2.0, 0.5}), 1.0);
  EXPECT_DOUBLE_EQ(point_polygon_distance(sq, {0.5, 0.5}), 0.0);
  EXPECT_NEAR(point_polygon_distance(sq, {2.0, 2.0}), std::sqrt(2.0), 1e-12);
  const Polygon other = {{3, 0}, {4, 0}, {4, 1}, {3, 1}};
  EXPECT_DOUBLE_EQ(polygon_distance(sq, other), 2.0);
  const Polygon overlapping = {{0.5, 0.5}, {1.5, 0.5}, {1.5, 1.5}, {0.5, 1.5}};
  EXPECT_DOUBLE_EQ(polygon_distance(sq, overlapping), 0.0);
  EXPECT_NEAR(ray_polygon({-1.0, 0.5}, {1.0, 0.0}, sq, 5.0), 1.0, 1e-12);
  EXPECT_LT(ray_polygon({-1.0, 2.0}, {1.0, 0.0}, sq, 5.0), 0.0);
  EXPECT_NEAR(ray_circle({0.0, 0.0}, {1.0, 0.0}, {3.0, 0.0}, 0.5, 5.0), 2.5, 1e-12);
}

// The pair distances skip the square root of pairs that cannot beat the best so far, and
// World::map_distance() measures cells it knows are apart with the disjoint case alone: both
// must give bit for bit the distance and nearest point of measuring every pair.
TEST(SimPolygon, PrunedDistancesEqualEveryPairMeasured) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.5, 1.5), yaw(-kPi, kPi);
  const Polygon shell = pepper_shell_footprint();
  const Polygon cell = {{0, 0}, {0.05, 0}, {0.05, 0.05}, {0, 0.05}};
  const auto every_pair = [](const Polygon& a, const Polygon& b, Vec2& on_b) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < a.size(); ++i)
      for (std::size_t j = 0; j < b.size(); ++j) {
        const Vec2 p = b[j], q = b[(j + 1) % b.size()];
        const double l2 = squared_norm(q - p);
        const Vec2 c = p + (q - p) * (l2 > 0.0 ? std::clamp(dot(a[i] - p, q - p) / l2, 0.0, 1.0) : 0.0);
        if (norm(a[i] - c) < best) best = norm(a[i] - c), on_b = c;
      }
    for (std::size_t j = 0; j < b.size(); ++j)
      for (std::size_t i = 0; i < a.size(); ++i) {
        const double d = point_segment_distance(b[j], a[i], a[(i + 1) % a.size()]);
        if (d < best) best = d, on_b = b[j];
      }
    return best;
  };
  int disjoint = 0;
  for (int k = 0; k < 5000; ++k) {
    Polygon a, b;
    transform_polygon(shell, Pose2{0.0, 0.0, yaw(rng)}, a);
    transform_polygon(k % 2 == 0 ? cell : shell, Pose2{u(rng), u(rng), yaw(rng)}, b);
    Vec2 on_full{}, on_pruned{};
    const double d = polygon_distance(a, b, &on_pruned);
    if (d == 0.0) continue;
    ++disjoint;
    ASSERT_EQ(d, every_pair(a, b, on_full));
    ASSERT_EQ(on_pruned, on_full);
    // Below a bound: the same; at or above it: the bound, nearest point untouched.
    Vec2 on_bound{-7.0, -7.0};
    ASSERT_EQ(disjoint_polygon_distance(a, b, d * 1.5, &on_bound), d);
    ASSERT_EQ(on_bound, on_full);
    on_bound = {-7.0, -7.0};
    ASSERT_EQ(disjoint_polygon_distance(a, b, d, &on_bound), d);
    ASSERT_EQ(on_bound, (Vec2{-7.0, -7.0}));
    // The point distance: the least over the edges, as measured edge by edge.
    const Vec2 p = b[0];
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < a.size(); ++i) best = std::min(best, point_segment_distance(p, a[i], a[(i + 1) % a.size()]));
    ASSERT_EQ(point_polygon_distance(a, p), best);
  }
  EXPECT_GT(disjoint, 3000);
}

TEST(SimWorld, FootprintToMapCellByHand) {
  const World w(floor_with_one_cell(), {});
  // The shell's flat front face is x = 0.18 for |y| <= 0.09: at x = 4.0 it is 0.82 m from the cell.
  const TruthDistance d = w.distance(footprint_at({4.0, 5.05, 0.0}), false);
  EXPECT_NEAR(d.distance, 0.82, 1e-9);
  EXPECT_EQ(d.kind, TruthKind::map);
  EXPECT_NEAR(d.nearest_point.x, 5.0, 1e-9);
  // Touching and overlapping count as 0.
  EXPECT_DOUBLE_EQ(w.distance(footprint_at({4.85, 5.05, 0.0}), false).distance, 0.0);
  // Turned around, the back corner (x = -0.25) leads: 1.0 - 0.25 from x = 6.1.
  EXPECT_NEAR(w.distance(footprint_at({6.35 + 0.0, 5.05, 0.0}), false).distance, 6.35 - 0.25 - 5.1, 1e-9);
}

TEST(SimWorld, OutsideTheMapAndUnknownAreSolid) {
  OccupancyGrid g(40, 40, 0.1, Pose2{0, 0, 0}, Cell::free);
  g.set(20, 30, Cell::unknown);
  const World w(g, {});
  EXPECT_TRUE(w.solid_at({-0.5, 1.0}));
  EXPECT_TRUE(w.solid_at({2.05, 3.05}));
  EXPECT_FALSE(w.solid_at({1.0, 1.0}));
  // Ray to the right edge of the grid at x = 4.0.
  EXPECT_NEAR(w.raycast({1.0, 1.05}, 0.0, 10.0), 3.0, 1e-9);
  // Ray up into the unknown cell [3.0, 3.1] in y.
  EXPECT_NEAR(w.raycast({2.05, 1.0}, kPi / 2, 10.0), 2.0, 1e-9);
  // The footprint near the left edge: the outside counts.
  EXPECT_NEAR(w.distance(footprint_at({0.5, 2.0, 0.0}), false).distance, 0.25, 1e-9);
}

TEST(SimWorld, ObstaclesByHand) {
  const OccupancyGrid g(100, 100, 0.1, Pose2{0, 0, 0}, Cell::free);
  ObstacleSpec box;
  box.type = ObstacleSpec::Type::box;
  box.pose = {6.0, 5.0, 0.0};
  box.size_x = 0.4, box.size_y = 0.4;
  ObstacleSpec cyl;
  cyl.type = ObstacleSpec::Type::cylinder;
  cyl.pose = {4.0, 2.0, 0.0};
  cyl.radius = 0.2;
  ObstacleSpec mov;
  mov.type = ObstacleSpec::Type::moving;
  mov.radius = 0.25;
  mov.waypoints = {{1.0, 8.0, 0.0}, {5.0, 8.0, 4.0}};
  World w(g, {box, cyl, mov});
  // Box face at x = 5.8, the shell's front at 5.18.
  TruthDistance d = w.distance(footprint_at({5.0, 5.0, 0.0}), false);
  EXPECT_NEAR(d.distance, 0.62, 1e-9);
  EXPECT_EQ(d.kind, TruthKind::box);
  // Cylinder below: the shell's left edge y = +0.237 faces down when yaw = pi... use yaw 0 and
  // put the robot above the cylinder: the right edge is y = -0.237.
  d = w.distance(footprint_at({4.0, 3.0, 0.0}), false);
  EXPECT_NEAR(d.distance, 3.0 - 0.237 - 2.2, 1e-9);
  EXPECT_EQ(d.kind, TruthKind::cylinder);
  // The moving disc holds at its ends and moves linearly between.
  w.set_time(2.0);
  EXPECT_NEAR(w.moving_positions()[0].x, 3.0, 1e-12);
  w.set_time(10.0);
  EXPECT_NEAR(w.moving_positions()[0].x, 5.0, 1e-12);
  EXPECT_NEAR(w.raycast({5.0, 6.0}, kPi / 2, 5.0), 1.75, 1e-9);
  // The person's disc counts only when asked.
  w.set_person(Vec2{8.0, 2.0}, 0.25);
  EXPECT_NEAR(w.raycast({6.0, 2.0}, 0.0, 5.0, true), 1.75, 1e-9);
  EXPECT_NEAR(w.raycast({6.0, 2.0}, 0.0, 5.0, false), 4.0, 1e-9);  // to the grid edge x = 10
}

TEST(SimWorld, CareHomeCorridorWidthFromRays) {
  const World w(load_map_server(WALKMATE_MAPS_DIR "/aaf_care_home.yaml"), {});
  // The ground-floor corridor at x = -25 is free from y = -71.0 to -69.15 (1.85 m).
  const Vec2 p{-25.0, -70.2};
  const double up = w.raycast(p, kPi / 2, 5.0), down = w.raycast(p, -kPi / 2, 5.0);
  EXPECT_NEAR(up + down, 1.90, 0.1);
  const TruthDistance d = w.distance(footprint_at({-25.0, -70.2, 0.0}), false);
  EXPECT_NEAR(d.distance, std::min(up, down) - 0.237, 0.06);
}

// The truth distance to the map skips cells it can prove are farther than the best so far (and
// runs of free cells a word at a time): its distance is the least over every solid cell within
// reach measured exactly, and its nearest point lies on that cell at that distance.
TEST(SimWorld, MapDistanceEqualsEveryCellMeasured) {
  const OccupancyGrid grid = load_map_server(WALKMATE_MAPS_DIR "/aaf_care_home.yaml");
  const World w(grid, {});
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ux(-31.0, -14.0), uy(-72.0, -66.0), yaw(-kPi, kPi);
  const double res = grid.resolution();
  int near_walls = 0;
  for (int k = 0; k < 30;) {
    const Pose2 pose{ux(rng), uy(rng), yaw(rng)};
    if (grid.at_world(pose.position()) != Cell::free) continue;  // mostly clear of the walls
    ++k;
    const Polygon shape = footprint_at(pose);
    const TruthDistance d = w.distance(shape, false);
    double best = World::kMaxQueryDistance;
    int c0 = 0, r0 = 0;
    ASSERT_TRUE(grid.world_to_cell(pose.position(), c0, r0));
    const int reach = static_cast<int>(std::ceil((World::kMaxQueryDistance + 0.5) / res));
    for (int r = r0 - reach; r <= r0 + reach; ++r)
      for (int c = c0 - reach; c <= c0 + reach; ++c) {
        if (grid.contains(c, r) && grid.at(c, r) == Cell::free) continue;
        // In the grid frame, as World measures.
        const double x0 = c * res, y0 = r * res;
        const Polygon square = {{x0, y0}, {x0 + res, y0}, {x0 + res, y0 + res}, {x0, y0 + res}};
        Polygon shape_grid = shape;
        for (Vec2& v : shape_grid) v = grid.map_T_grid().inverse_transform(v);
        best = std::min(best, polygon_distance(shape_grid, square));
      }
    ASSERT_EQ(d.distance, best) << pose.x << " " << pose.y << " " << pose.yaw;
    if (best > 0.0 && best < World::kMaxQueryDistance) {  // (an overlap's point is a cell corner)
      ++near_walls;
      EXPECT_NEAR(point_polygon_distance(shape, d.nearest_point), best, 1e-9);
    }
  }
  EXPECT_GE(near_walls, 10);
}
