#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "planning_fixtures.hpp"
#include "walkmate/planning/corridor_planner.hpp"
#include "walkmate/planning/grid_search.hpp"

namespace walkmate {

namespace {

using namespace std::chrono_literals;

PlanningConfig config() {
  PlanningConfig c;
  c.seed = 7;
  c.time_budget = 0.05;
  return c;
}


// The grid search over m with the footprint's required clearance.
GridSearch grid_search(const test::LoadedMap& m) {
  const PlanningConfig cfg;
  return GridSearch(*m.grid, *m.field,
                    grid_required_distance(circumscribed_radius(cfg.footprint), cfg.safety_margin, m.grid->resolution()));
}

// The planner on m with a one-point route to b, started.
void start_with_route(CorridorPlanner& planner, const test::LoadedMap& m, Vec2 b) {
  planner.configure(config());
  planner.set_map(m.grid, m.field);
  planner.set_route({{b.x, b.y, 0.0}});
  planner.start();
}

// Two traversable points 8-14 m apart in the same component of the map.
void pick_pair(const test::LoadedMap& m, Vec2& a, Vec2& b) {
  const GridSearch gs = grid_search(m);
  bool have_a = false;
  for (int r = 0; r < m.grid->height(); r += 4)
    for (int c = 0; c < m.grid->width(); c += 4) {
      const Vec2 p = m.grid->cell_center(c, r);
      if (!gs.traversable(p) || m.field->distance(p) < 0.6) continue;
      if (!have_a) {
        a = p, have_a = true;
      } else if (gs.component(p) == gs.component(a) && norm(p - a) > 8.0 && norm(p - a) < 14.0 && gs.search(a, p).found) {
        b = p;
        return;
      }
    }
  FAIL() << "no pair";
}

// m with b closed in by a ring of occupied cells (no path reaches it).
test::LoadedMap closed_in(const test::LoadedMap& m, Vec2 b) {
  test::LoadedMap closed;
  closed.grid = std::make_shared<OccupancyGrid>(*m.grid);
  for (int r = 0; r < closed.grid->height(); ++r)
    for (int c = 0; c < closed.grid->width(); ++c) {
      const double d = norm(closed.grid->cell_center(c, r) - b);
      if (d > 0.5 && d < 0.65) closed.grid->set(c, r, Cell::occupied);
    }
  closed.field = std::make_shared<DistanceField>();
  closed.field->build(*closed.grid);
  return closed;
}

// The planner configured on g4s_office with a one-point route to b, which a ring closes in;
// a is a start 8-14 m from it. Not started.
void route_to_a_closed_in_goal(CorridorPlanner& planner, Vec2& a, Vec2& b) {
  const auto m = test::load_map("g4s_office");
  pick_pair(m, a, b);
  const test::LoadedMap closed = closed_in(m, b);
  planner.configure(config());
  planner.set_map(closed.grid, closed.field);
  planner.set_route({{b.x, b.y, 0.0}});
}

}  // namespace

TEST(CorridorPlanner, RouteCorridorAndReplanAfterTheCorridorIsBlocked) {
  const auto m = test::load_map("g4s_office");
  Vec2 a, b;
  pick_pair(m, a, b);
  CorridorPlanner planner;
  start_with_route(planner, m, b);
  const PlanRequest req{{a.x, a.y, 0.0}, {}, 0.0};
  Corridor c;
  ASSERT_TRUE(test::wait_for(planner, req, [&] { return planner.latest(c); }));
  EXPECT_EQ(c.status, Status::ok);
  EXPECT_EQ(planner.status(), Status::ok);
  EXPECT_LT(norm(c.points[0].pose.position() - a), 1e-9);
  EXPECT_LT(norm(c.points[c.size - 1].pose.position() - b), 1e-9);
  EXPECT_TRUE(c.goal_is_final);
  EXPECT_GE(c.min_clearance, config().safety_margin - 1e-9);
  EXPECT_GT(suggest(c, req.map_T_base, 0.3).speed(), 0.1);

  // Block the corridor halfway with a 0.8 m disc of occupied cells (a trolley left in the hall).
  const Vec2 block = pose_at(c, 0.5 * c.length).position();
  auto blocked = std::make_shared<OccupancyGrid>(*m.grid);
  for (int r = 0; r < blocked->height(); ++r)
    for (int col = 0; col < blocked->width(); ++col)
      if (norm(blocked->cell_center(col, r) - block) < 0.8) blocked->set(col, r, Cell::occupied);
  auto field = std::make_shared<DistanceField>();
  field->build(*blocked);
  const std::uint64_t before = c.sequence;
  planner.set_map(blocked, field, block - Vec2{0.8, 0.8}, block + Vec2{0.8, 0.8});
  Corridor n;
  ASSERT_TRUE(test::wait_for(planner, req, [&] { return planner.latest(n) ? n.sequence > before : planner.status() != Status::ok; }));
  EXPECT_GE(planner.stats().map_replans, 1u);
  EXPECT_GE(planner.stats().invalid_replans, 1u);
  if (planner.status() == Status::ok) {
    // The new corridor goes round the obstacle with the footprint's margin.
    for (std::size_t i = 0; i < n.size; ++i)
      EXPECT_GT(norm(n.points[i].pose.position() - block), 0.8 + circumscribed_radius(config().footprint)) << i;
    EXPECT_GE(n.min_clearance, config().safety_margin - 1e-9);
  } else {
    EXPECT_EQ(planner.status(), Status::planning_no_path);
  }
  planner.stop();
}

TEST(CorridorPlanner, NoValidPathMeansNoCorridor) {
  Vec2 a, b;
  CorridorPlanner planner;
  route_to_a_closed_in_goal(planner, a, b);
  planner.start();
  const PlanRequest req{{a.x, a.y, 0.0}, {}, 0.0};
  ASSERT_TRUE(test::wait_for(planner, req, [&] { return planner.status() == Status::planning_no_path; }));
  Corridor c;
  EXPECT_FALSE(planner.latest(c));
  EXPECT_GE(planner.stats().failures, 1u);
  planner.stop();
}

TEST(CorridorPlanner, AfterAFailureRetriesAQuarterSecondOfStepTimeLater) {
  // The retry waits on the requests' step time, not the wall clock: a simulated run, which
  // runs many times faster than real time, retries at the same simulated moments as the robot.
  Vec2 a, b;
  CorridorPlanner planner;
  route_to_a_closed_in_goal(planner, a, b);
  planner.start_inline();
  const auto plan_at = [&](double stamp) {
    planner.request({{a.x, a.y, 0.0}, {}, stamp});
    planner.plan_now();
    return planner.stats().plans;
  };
  ASSERT_EQ(plan_at(10.0), 1u);
  EXPECT_EQ(planner.status(), Status::planning_no_path);
  std::this_thread::sleep_for(300ms);  // wall time passes; step time does not
  EXPECT_EQ(plan_at(10.1), 1u);
  EXPECT_EQ(plan_at(10.3), 2u);
}

TEST(CorridorPlanner, IntentLookAheadFollowsThePush) {
  const auto m = test::load_map("g4s_office");
  Vec2 a, b;
  pick_pair(m, a, b);
  CorridorPlanner planner;
  planner.configure(config());
  planner.set_map(m.grid, m.field);
  planner.start();
  // The person pushes towards b.
  const Vec2 push = normalized(b - a) * 0.3;
  const PlanRequest req{{a.x, a.y, std::atan2(push.y, push.x)}, push, 0.0};
  Corridor c;
  ASSERT_TRUE(test::wait_for(planner, req, [&] { return planner.latest(c); }));
  EXPECT_FALSE(c.goal_is_final);
  const Vec2 to_goal = c.goal.position() - a;
  EXPECT_GT(norm(to_goal), 0.1);
  // The look-ahead goal lies ahead along the push (snapped within the snap radius).
  EXPECT_GT(dot(to_goal, normalized(push)), 0.0);
  // Turning the push around replans towards the new direction.
  const PlanRequest back{{a.x, a.y, 0.0}, -push, 0.0};
  const std::uint64_t before = c.sequence;
  ASSERT_TRUE(test::wait_for(planner, back, [&] { return planner.latest(c) && c.sequence > before; }));
  EXPECT_GE(planner.stats().intent_replans, 1u);
  EXPECT_GT(dot(c.goal.position() - a, -push), 0.0);
  planner.stop();
}

TEST(CorridorPlanner, HandOffIsConsistentUnderConcurrentReads) {
  // The step reads while the worker keeps publishing (the push alternates, forcing replans).
  // Run under ThreadSanitizer (-DWALKMATE_SANITIZE=thread) this also checks the buffer's races.
  const auto m = test::load_map("g4s_office");
  Vec2 a, b;
  pick_pair(m, a, b);
  PlanningConfig cfg = config();
  cfg.worker_period = 0.002;
  CorridorPlanner planner;
  planner.configure(cfg);
  planner.set_map(m.grid, m.field);
  planner.start();
  const Vec2 push = normalized(b - a) * 0.3;
  Corridor c;
  // The first corridor waits for the per-map set-up (slow under the sanitizer).
  ASSERT_TRUE(test::wait_for(planner, {{a.x, a.y, 0.0}, push, 0.0}, [&] { return planner.latest(c); }));
  std::uint64_t last = c.sequence, reads = 0, distinct = 0;
  const auto until = std::chrono::steady_clock::now() + 1500ms;
  int k = 0;
  while (std::chrono::steady_clock::now() < until) {
    planner.request({{a.x, a.y, 0.0}, (++k / 50) % 2 == 0 ? push : -push, 0.0});
    if (!planner.latest(c)) continue;
    ++reads;
    ASSERT_LE(c.size, Corridor::kCapacity);
    ASSERT_GE(c.sequence, last);  // never an older corridor after a newer one
    if (c.sequence != last) ++distinct;
    last = c.sequence;
    for (std::size_t i = 1; i < c.size; ++i) ASSERT_GE(c.points[i].s, c.points[i - 1].s);
    ASSERT_NEAR(c.points[c.size - 1].s, c.length, 1e-9);
    std::this_thread::sleep_for(1ms);
  }
  planner.stop();
  EXPECT_GT(reads, 100u);
  EXPECT_GE(distinct, 1u);  // the worker kept publishing while the step read
}

TEST(CorridorPlanner, GoalModeLeadsToAMovingGoalBeforeTheRoute) {
  // Follow mode's request: a goal (the place beside the walking person) that moves. The corridor
  // leads there, not along the route that is set, and follows the goal when it moves further
  // than goal_replan_distance; a smaller move keeps the corridor.
  const auto m = test::load_map("g4s_office");
  Vec2 a, b;
  pick_pair(m, a, b);
  CorridorPlanner planner;
  start_with_route(planner, m, b);  // the therapist's route: the goal comes first
  // A goal 2 m from a along the grid's shortest path toward b (so that it is reachable).
  const GridPath route = grid_search(m).search(a, b);
  ASSERT_TRUE(route.found);
  Vec2 g = route.points.back();
  for (const Vec2& p : route.points) {
    if (norm(p - a) >= 2.0) {
      g = p;
      break;
    }
  }
  PlanRequest req{{a.x, a.y, 0.0}, {}, 0.0};
  req.has_goal = true;
  req.goal = {g.x, g.y, 0.0};
  Corridor c;
  ASSERT_TRUE(test::wait_for(planner, req, [&] { return planner.latest(c); }));
  EXPECT_LT(norm(c.points[c.size - 1].pose.position() - g), 1e-9);
  EXPECT_LT(norm(c.goal.position() - g), 1e-9);
  EXPECT_FALSE(c.goal_is_final);
  EXPECT_LT(c.length, norm(g - a) + 1.0);  // to the goal, not on to the route's end
  // A small move of the goal (0.1 m): the corridor stays.
  const std::uint64_t first = c.sequence;
  PlanRequest nudged = req;
  nudged.goal = {g.x + 0.1, g.y, 0.0};
  for (int i = 0; i < 20; ++i) {
    planner.request(nudged);
    std::this_thread::sleep_for(5ms);
  }
  ASSERT_TRUE(planner.latest(c));
  EXPECT_EQ(c.sequence, first);
  // The goal walks on along the route (1 m further): a new corridor leads to it.
  Vec2 g2 = g;
  for (const Vec2& p : route.points) {
    if (norm(p - a) >= 3.0) {
      g2 = p;
      break;
    }
  }
  ASSERT_GT(norm(g2 - g), config().goal_replan_distance);
  PlanRequest moved = req;
  moved.goal = {g2.x, g2.y, 0.0};
  ASSERT_TRUE(test::wait_for(planner, moved, [&] { return planner.latest(c) && c.sequence > first; }));
  EXPECT_LT(norm(c.points[c.size - 1].pose.position() - g2), 1e-9);
  EXPECT_EQ(planner.status(), Status::ok);
  planner.stop();
}

}  // namespace walkmate
