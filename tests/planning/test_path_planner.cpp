#include <gtest/gtest.h>

#include "planning_fixtures.hpp"
#include "walkmate/planning/grid_search.hpp"
#include "walkmate/planning/path_planner.hpp"

namespace walkmate {

namespace {

bool path_crosses(const std::vector<Pose2>& poses, Vec2 q0, Vec2 q1) {
  for (std::size_t i = 1; i < poses.size(); ++i)
    if (test::segments_cross(poses[i - 1].position(), poses[i].position(), q0, q1)) return true;
  return false;
}

PlanningConfig test_config() {
  PlanningConfig c;
  c.seed = 42;
  c.time_budget = 0.2;  // generous: these tests check behaviour, the benchmark checks time
  return c;
}

// The approach poses of the first door of ut_gdc_3ne that the sampling planner alone connects
// and no straight motion does.
void sampled_door_query(const test::LoadedMap& m, const PlanningConfig& cfg, Pose2& a, Pose2& b) {
  PathPlanner planner;
  planner.configure(cfg);
  planner.set_map(m.grid, m.field);
  for (const auto& door : test::load_doors()) {
    a = door.approach.at(0), b = door.approach.at(1);
    if (planner.valid(a) && planner.valid(b) && planner.plan(a, b).source == PathSource::sampling) return;
  }
  FAIL() << "no door needs the sampling planner";
}

}  // namespace

TEST(PathPlanner, PassesThroughDoorways) {
  const auto m = test::load_map("ut_gdc_3ne");
  PathPlanner planner;
  planner.configure(test_config());
  planner.set_map(m.grid, m.field);
  const PlanningConfig& cfg = planner.config();
  int passable = 0, passed = 0, through_own = 0;
  std::vector<std::string> failed;
  const auto doors = test::load_doors();
  for (const auto& door : doors) {
    const Pose2 a = door.approach.at(0), b = door.approach.at(1);
    if (!planner.valid(a) || !planner.valid(b)) continue;  // approach pose in clutter
    ++passable;
    const PlannedPath p = planner.plan(a, b);
    if (p.status != Status::ok) {
      failed.push_back(door.name);
      continue;
    }
    ++passed;
    EXPECT_TRUE(planner.path_valid(p.poses)) << door.name;
    EXPECT_GE(p.min_clearance, cfg.safety_margin - 1e-9) << door.name;
    EXPECT_NEAR(p.poses.front().x, a.x, 1e-9);
    EXPECT_NEAR(p.poses.back().y, b.y, 1e-9);
    // The door joins two rooms: the path goes through a door opening (the corner segment
    // extended a little, as the corners sit on the jambs): this one, or for rooms with two
    // doors possibly the other.
    const auto crosses = [&](const test::Door& d) {
      const Vec2 mid = (d.corner1 + d.corner2) * 0.5, half = (d.corner2 - d.corner1) * 0.75;
      return path_crosses(p.poses, mid - half, mid + half);
    };
    bool any = false;
    for (const auto& d : doors) any = any || crosses(d);
    EXPECT_TRUE(any) << door.name;
    if (crosses(door)) ++through_own;
  }
  EXPECT_GE(passable, 12);
  // d3_516 is the one known miss: its clear opening is about 0.69 m at best (field 0.343 m on
  // the door line) for Pepper's 0.474 m width plus 2 x 0.10 m margin, with the field's up to
  // one-cell under-estimate on top; RRTConnect finds no way through it in 2 s either.
  EXPECT_GE(passed, passable - 1);
  for (const auto& f : failed) EXPECT_EQ(f, "d3_516");
  EXPECT_GE(through_own, passed * 8 / 10);
}

TEST(PathPlanner, ReportsNoPathAndInvalidGoal) {
  const auto m = test::load_map("intel_lab");
  PathPlanner planner;
  PlanningConfig cfg = test_config();
  planner.configure(cfg);
  planner.set_map(m.grid, m.field);
  // Wall in a free goal with a ring of occupied cells (a room whose door was closed): the
  // start outside cannot reach it.
  const GridSearch gs(*m.grid, *m.field,
                      grid_required_distance(circumscribed_radius(cfg.footprint), cfg.safety_margin, m.grid->resolution()));
  Vec2 goal_p{}, start_p{};
  bool have_goal = false, have_start = false;
  for (int r = 0; r < m.grid->height() && !have_start; r += 5)
    for (int c = 0; c < m.grid->width() && !have_start; c += 5) {
      const Vec2 p = m.grid->cell_center(c, r);
      if (!gs.traversable(p) || m.field->distance(p) < 0.8) continue;
      if (!have_goal) goal_p = p, have_goal = true;
      else if (norm(p - goal_p) > 5.0 && gs.component(p) == gs.component(goal_p)) start_p = p, have_start = true;
    }
  ASSERT_TRUE(have_goal && have_start);
  auto closed = std::make_shared<OccupancyGrid>(*m.grid);
  for (int r = 0; r < closed->height(); ++r)
    for (int c = 0; c < closed->width(); ++c) {
      const double d = norm(closed->cell_center(c, r) - goal_p);
      if (d > 0.6 && d < 0.75) closed->set(c, r, Cell::occupied);
    }
  auto closed_field = std::make_shared<DistanceField>();
  closed_field->build(*closed);
  planner.set_map(closed, closed_field);
  const Pose2 start{start_p.x, start_p.y, 0.0}, goal{goal_p.x, goal_p.y, 0.0};
  ASSERT_TRUE(planner.valid(start));
  ASSERT_TRUE(planner.valid(goal));
  const PlannedPath none = planner.plan(start, goal);
  EXPECT_EQ(none.status, Status::planning_no_path);
  EXPECT_TRUE(none.poses.empty());
  // On the original map the same query succeeds.
  planner.set_map(m.grid, m.field);
  EXPECT_EQ(planner.plan(start, goal).status, Status::ok);

  // Goal inside unknown space (the map's corner): no footprint yaw fits there.
  const Vec2 corner = m.grid->cell_center(2, 2);
  const PlannedPath bad = planner.plan(start, {corner.x, corner.y, 0.0});
  EXPECT_EQ(bad.status, Status::planning_goal_invalid);
}

TEST(PathPlanner, SamplingPlannerAloneFindsClearPaths) {
  // Without the grid routes the RRTConnect path must still keep the margin.
  const auto m = test::load_map("ut_gdc_3ne");
  PathPlanner planner;
  PlanningConfig cfg = test_config();
  cfg.grid_routes = false;
  cfg.warm_start = false;
  cfg.time_budget = 1.0;  // RRTConnect returns at its first solution; this bounds the misses
  planner.configure(cfg);
  planner.set_map(m.grid, m.field);
  int ok = 0, tried = 0;
  for (const auto& door : test::load_doors()) {
    const Pose2 a = door.approach.at(0), b = door.approach.at(1);
    if (!planner.valid(a) || !planner.valid(b)) continue;
    ++tried;
    const PlannedPath p = planner.plan(a, b);
    if (p.status != Status::ok) continue;
    ++ok;
    EXPECT_TRUE(p.source == PathSource::sampling || p.source == PathSource::straight) << to_string(p.source);
    EXPECT_TRUE(planner.path_valid(p.poses)) << door.name;
    EXPECT_GE(p.min_clearance, cfg.safety_margin - 1e-9) << door.name;
  }
  EXPECT_GE(ok, tried * 9 / 10);
}

}  // namespace walkmate

namespace walkmate {
namespace {

// The yaw half-way along a path's straight stretch (between vertices, away from the ends).
double yaw_midway(const std::vector<Pose2>& poses) {
  double total = 0.0;
  for (std::size_t i = 1; i < poses.size(); ++i) total += norm(poses[i].position() - poses[i - 1].position());
  double s = 0.0;
  for (std::size_t i = 1; i < poses.size(); ++i) {
    const double len = norm(poses[i].position() - poses[i - 1].position());
    if (s + len >= 0.5 * total) {
      const double t = len > 0.0 ? (0.5 * total - s) / len : 0.0;
      return wrap_angle(poses[i - 1].yaw + wrap_angle(poses[i].yaw - poses[i - 1].yaw) * t);
    }
    s += len;
  }
  return poses.back().yaw;
}

}  // namespace

TEST(PathPlanner, FacesAlongTheWayAndTurnsNearTheEnds) {
  // The care home's north corridor, straight: the start faces east, the goal north. The base
  // must face north along the way (the person walks behind it), not turn over the whole 6 m.
  const auto m = test::load_map("aaf_care_home");
  PathPlanner planner;
  planner.configure(test_config());
  planner.set_map(m.grid, m.field);
  const Pose2 start{-4.75, -69.6, 0.0}, goal{-4.7, -63.6, kPi / 2};
  ASSERT_TRUE(planner.valid(start) && planner.valid(goal));
  const PlannedPath p = planner.plan(start, goal);
  ASSERT_EQ(p.status, Status::ok);
  EXPECT_TRUE(planner.path_valid(p.poses));
  EXPECT_NEAR(yaw_midway(p.poses), kPi / 2, 0.1);
  EXPECT_NEAR(p.poses.front().yaw, 0.0, 1e-9);  // the start pose is the base's own

  // Pushed at the front shoulders the base drives reversed: its back leads along the way.
  PlanningConfig reversed = test_config();
  reversed.travel_yaw_offset = kPi;
  PathPlanner backwards;
  backwards.configure(reversed);
  backwards.set_map(m.grid, m.field);
  const Pose2 rstart{-4.75, -69.6, kPi}, rgoal{-4.7, -63.6, -kPi / 2};
  const PlannedPath r = backwards.plan(rstart, rgoal);
  ASSERT_EQ(r.status, Status::ok);
  EXPECT_TRUE(backwards.path_valid(r.poses));
  EXPECT_NEAR(wrap_angle(yaw_midway(r.poses) + kPi / 2), 0.0, 0.1);
}

TEST(PathPlanner, SameRequestSamePathWhateverRanBefore) {
  // The path simplifier's random shortcuts are seeded per plan: a second planner with the same
  // seed, after other plans in the same process, returns the very same path.
  const auto m = test::load_map("intel_lab");
  const auto run = [&](int warmup) {
    PathPlanner planner;
    planner.configure(test_config());
    planner.set_map(m.grid, m.field);
    for (int i = 0; i < warmup; ++i) (void)planner.plan({5.4, 5.4, 0.0}, {17.3, 20.9, 0.0});
    return planner.plan({4.6, 6.7, 0.0}, {17.3, 20.9, 0.0});
  };
  const PlannedPath a = run(0), b = run(3);
  ASSERT_EQ(a.status, Status::ok);
  ASSERT_EQ(a.poses.size(), b.poses.size());
  for (std::size_t i = 0; i < a.poses.size(); ++i) {
    EXPECT_EQ(a.poses[i].x, b.poses[i].x);
    EXPECT_EQ(a.poses[i].y, b.poses[i].y);
    EXPECT_EQ(a.poses[i].yaw, b.poses[i].yaw);
  }
}

TEST(PathPlanner, SampledPathsDependOnlyOnTheSeed) {
  // Each planner's samplers are seeded from its own seed, not from OMPL's process-wide
  // sequence: a second planner with the same seed, made after the first, samples the same path.
  const auto m = test::load_map("ut_gdc_3ne");
  PlanningConfig cfg = test_config();
  cfg.grid_routes = false;
  cfg.time_budget = 1.0;
  Pose2 a, b;
  sampled_door_query(m, cfg, a, b);
  const auto run = [&] {
    PathPlanner planner;
    planner.configure(cfg);
    planner.set_map(m.grid, m.field);
    planner.measure_budget_in_work();
    return planner.plan(a, b);
  };
  const PlannedPath first = run(), second = run();
  ASSERT_EQ(first.status, Status::ok);
  ASSERT_EQ(first.source, PathSource::sampling);
  ASSERT_EQ(first.poses.size(), second.poses.size());
  for (std::size_t i = 0; i < first.poses.size(); ++i) {
    EXPECT_EQ(first.poses[i].x, second.poses[i].x);
    EXPECT_EQ(first.poses[i].y, second.poses[i].y);
  }
}

TEST(PathPlanner, AWorkBudgetIsCountedInFootprintChecks) {
  // Measured in work, a budget worth less than one check stops the sampling planner before
  // it starts, however fast the machine; the same budget on the wall clock finds the path.
  const auto m = test::load_map("ut_gdc_3ne");
  PlanningConfig cfg = test_config();
  cfg.grid_routes = false;
  cfg.time_budget = 0.5;
  cfg.inline_check_cost = 2.0 * cfg.time_budget;
  Pose2 a, b;
  sampled_door_query(m, cfg, a, b);
  PathPlanner planner;
  planner.configure(cfg);
  planner.set_map(m.grid, m.field);
  ASSERT_EQ(planner.plan(a, b).status, Status::ok);
  planner.measure_budget_in_work();
  EXPECT_EQ(planner.plan(a, b).status, Status::planning_no_path);
}

}  // namespace walkmate
