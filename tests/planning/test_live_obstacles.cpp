// Live obstacles (laser hits the map lacks) in the planner: a chair left in the care home's
// corridor, which the map does not hold, is planned around; when it goes the corridor is straight
// again; the grid masks are patched and restored; the step-side hand-off is decimated.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "planning_fixtures.hpp"
#include "walkmate/planning/corridor_planner.hpp"
#include "walkmate/planning/grid_search.hpp"
#include "walkmate/planning/path_planner.hpp"

namespace walkmate {
namespace {

using namespace std::chrono_literals;

// maps/scenarios/care_home_chair.yaml: the walk and the chair (0.45 m box at 0.3 rad).
const Pose2 kStart{-30.0, -70.2, 0.0}, kGoal{-16.0, -70.2, 0.0};
const Vec2 kChair{-23.0, -70.0};

// The chair's cells on the map's lattice (what the LocalClearanceMap would report, both faces).
LiveObstacles chair_cells(const OccupancyGrid& grid, double stamp) {
  LiveObstacles o;
  o.cell_size = grid.resolution();
  o.stamp = stamp;
  int c0 = 0, r0 = 0;
  EXPECT_TRUE(grid.world_to_cell(kChair, c0, r0));
  for (int r = r0 - 8; r <= r0 + 8; ++r)
    for (int c = c0 - 8; c <= c0 + 8; ++c) {
      const Vec2 p = grid.cell_center(c, r);
      const Vec2 q = rotate(p - kChair, -0.3);  // in the chair's frame
      if (std::fabs(q.x) <= 0.225 && std::fabs(q.y) <= 0.225) o.points[static_cast<std::size_t>(o.count++)] = p;
    }
  return o;
}

double distance_to_points(Vec2 p, const LiveObstacles& o) {
  double d = 1e9;
  for (int i = 0; i < o.count; ++i) d = std::min(d, norm(o.points[static_cast<std::size_t>(i)] - p));
  return d;
}

PlanningConfig config() {
  PlanningConfig c;
  c.seed = 11;
  c.time_budget = 0.05;
  return c;
}

TEST(LiveObstacles, PathPlannerGoesAroundALiveChairAndDropsItWhenItGoes) {
  const auto m = test::load_map("aaf_care_home");
  PathPlanner planner;
  planner.configure(config());
  planner.set_map(m.grid, m.field);
  const PlannedPath free_path = planner.plan(kStart, kGoal);
  ASSERT_EQ(free_path.status, Status::ok);
  EXPECT_EQ(free_path.source, PathSource::straight);  // the corridor is clear in the map

  const LiveObstacles chair = chair_cells(*m.grid, 1.0);
  ASSERT_GT(chair.count, 50);
  planner.set_live_obstacles(chair);
  EXPECT_FALSE(planner.path_valid({kStart, kGoal}));  // the straight walk hits the chair
  EXPECT_LT(planner.distance(kChair), 0.01);
  EXPECT_GT(planner.distance(kStart.position()), 0.3);  // far from the chair only the map counts
  const PlannedPath around = planner.plan(kStart, kGoal);
  ASSERT_EQ(around.status, Status::ok);
  EXPECT_NE(around.source, PathSource::straight);
  EXPECT_TRUE(planner.path_valid(around.poses));
  EXPECT_GE(around.min_clearance, config().safety_margin - 1e-9);
  // Round the chair in the same corridor, not round the building: a detour of at most 2 m.
  EXPECT_LT(around.length, norm(kGoal.position() - kStart.position()) + 2.0);
  // Every point of the path keeps the footprint's circumscribed disc off the chair's cells...
  // except where the polygon, turned along the passage, fits: the exact check said so; here
  // the inscribed disc plus the margin is the bound that holds whatever the yaw.
  const double inscribed = inscribed_radius(config().footprint);
  for (std::size_t i = 1; i < around.poses.size(); ++i) {
    const Vec2 a = around.poses[i - 1].position(), b = around.poses[i].position();
    for (int k = 0; k <= 50; ++k) {
      const Vec2 p = a + (b - a) * (k / 50.0);
      EXPECT_GT(distance_to_points(p, chair), inscribed + config().safety_margin) << p.x << " " << p.y;
    }
  }

  LiveObstacles gone;
  gone.cell_size = chair.cell_size;
  gone.stamp = 2.0;
  planner.set_live_obstacles(gone);
  EXPECT_TRUE(planner.path_valid({kStart, kGoal}));
  EXPECT_DOUBLE_EQ(planner.distance(kChair), m.field->distance(kChair));
  const PlannedPath again = planner.plan(kStart, kGoal);
  ASSERT_EQ(again.status, Status::ok);
  EXPECT_EQ(again.source, PathSource::straight);
}

TEST(LiveObstacles, GridSearchMasksLiveCellsAndRestoresThem) {
  const auto m = test::load_map("aaf_care_home");
  const PlanningConfig cfg;
  const double required = grid_required_distance(circumscribed_radius(cfg.footprint), cfg.safety_margin, m.grid->resolution());
  GridSearch gs(*m.grid, *m.field, required);
  const std::size_t before = gs.traversable_count();
  ASSERT_TRUE(gs.traversable(kChair));
  // The chair as a field of its own (an OccupancyGrid around it with its cells occupied).
  OccupancyGrid local(200, 200, m.grid->resolution(), Pose2{kChair.x - 5.0, kChair.y - 5.0, 0.0}, Cell::free);
  const LiveObstacles chair = chair_cells(*m.grid, 0.0);
  for (int i = 0; i < chair.count; ++i) {
    int c = 0, r = 0;
    ASSERT_TRUE(local.world_to_cell(chair.points[static_cast<std::size_t>(i)], c, r));
    local.set(c, r, Cell::occupied);
  }
  DistanceField live;
  live.build(local, false, 2.0);
  gs.set_live(&live, kChair - Vec2{1.0, 1.0}, kChair + Vec2{1.0, 1.0});
  EXPECT_FALSE(gs.traversable(kChair));
  EXPECT_FALSE(gs.traversable(kChair + Vec2{0.0, -0.5}));  // within the required distance
  EXPECT_LT(gs.traversable_count(), before);
  EXPECT_FALSE(gs.search(kStart.position(), kChair + Vec2{0.0, -0.5}).found);
  gs.set_live(nullptr, {1.0, 1.0}, {0.0, 0.0});
  EXPECT_TRUE(gs.traversable(kChair));
  EXPECT_EQ(gs.traversable_count(), before);
}


TEST(LiveObstacles, CorridorPlannerReplansRoundALiveChairAndBackWhenItGoes) {
  const auto m = test::load_map("aaf_care_home");
  CorridorPlanner planner;
  PlanningConfig cfg = config();
  cfg.live_period = 0.25;
  planner.configure(cfg);
  planner.set_map(m.grid, m.field);
  planner.set_route({kGoal});
  planner.start();
  const PlanRequest req{kStart, {}, 0.0};
  Corridor c;
  ASSERT_TRUE(test::wait_for(planner, req, [&] { return planner.latest(c); }));
  const auto straight = [](const Corridor& k) {
    for (std::size_t i = 0; i < k.size; ++i)
      if (std::fabs(k.points[i].pose.y - kStart.y) > 0.02) return false;
    return true;
  };
  EXPECT_TRUE(straight(c));

  // The chair appears (a first sighting goes at once): the corridor leads round it.
  const LiveObstacles chair = chair_cells(*m.grid, 1.0);
  planner.set_live_obstacles(chair);
  const std::uint64_t first = c.sequence;
  ASSERT_TRUE(test::wait_for(planner, req, [&] { return planner.latest(c) && c.sequence > first; }));
  EXPECT_FALSE(straight(c));
  double closest = 1e9;
  for (std::size_t i = 0; i < c.size; ++i) closest = std::min(closest, distance_to_points(c.points[i].pose.position(), chair));
  EXPECT_GT(closest, inscribed_radius(cfg.footprint) + cfg.safety_margin);
  EXPECT_LT(c.length, norm(kGoal.position() - kStart.position()) + 2.0);
  const PlannerStats s1 = planner.stats();
  EXPECT_EQ(s1.live_updates, 1u);
  EXPECT_GE(s1.live_replans + s1.invalid_replans, 1u);

  // A changed snapshot within live_period is held back (decimation); an identical one never goes.
  LiveObstacles moved = chair;
  moved.stamp = 1.1;
  moved.points[0].x += moved.cell_size;
  planner.set_live_obstacles(moved);
  planner.set_live_obstacles(chair);
  std::this_thread::sleep_for(200ms);
  EXPECT_EQ(planner.stats().live_updates, 1u);

  // The chair is taken away: the corridor is straight again.
  LiveObstacles gone;
  gone.cell_size = chair.cell_size;
  gone.stamp = 1.5;
  planner.set_live_obstacles(gone);
  const std::uint64_t second = c.sequence;
  ASSERT_TRUE(test::wait_for(planner, req, [&] { return planner.latest(c) && c.sequence > second && straight(c); }));
  EXPECT_EQ(planner.stats().live_updates, 2u);
  planner.stop();
}

}  // namespace
}  // namespace walkmate
