// LocalClearanceMap: the prior map in the window equals the global exact queries; live laser and
// sonar hits appear, decay, are cleared by later beams, and stay put while the window rolls.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "clearance/map_fixtures.hpp"
#include "walkmate/clearance/footprint_clearance.hpp"
#include "walkmate/clearance/local_clearance_map.hpp"
#include "walkmate/core/error.hpp"

namespace walkmate {
namespace {

using test::simulate;

LocalClearanceConfig no_sonar() {
  LocalClearanceConfig c;
  c.use_sonars = false;
  return c;
}

TEST(LocalClearanceMap, PriorOnlyEqualsTheGlobalExactQueries) {
  const OccupancyGrid g = test::load_map("intel_lab");
  const Footprint fp;
  LocalClearanceConfig cfg;
  FootprintClearance global;
  ClearanceConfig gcfg;
  gcfg.query_range_m = cfg.query_range_m;
  global.configure(g, fp, gcfg);
  LocalClearanceMap local;
  local.configure(cfg, fp, pepper_sensor_layout(), &g);
  std::mt19937 rng(81);
  std::uniform_real_distribution<double> u(1.0, 28.0), yaw(-kPi, kPi), off(-0.3, 0.3);
  int compared = 0;
  for (int k = 0; k < 300; ++k) {
    const Pose2 p{u(rng), u(rng), yaw(rng)};
    if (g.at_world(p.position()) != Cell::free) continue;
    ASSERT_EQ(local.update(k * 0.02, p, SensorFrame{}), Status::ok);
    ASSERT_EQ(local.live_cells(), 0);
    const Pose2 q{p.x + off(rng), p.y + off(rng), yaw(rng)};  // the blender probes nearby poses
    const ClearanceResult a = local.clearance(q), b = global.clearance(q);
    ASSERT_EQ(a.beyond_range, b.beyond_range);
    ASSERT_EQ(a.in_collision, b.in_collision);
    if (!a.beyond_range) {
      ASSERT_NEAR(a.distance, b.distance, 1e-9);
    }
    ASSERT_EQ(local.in_collision(q), global.in_collision(q));
    const Vec2 d{std::cos(yaw(rng)), std::sin(yaw(rng))};
    ASSERT_NEAR(local.sweep(q, d, DirectionFrame::map, 1.0).distance, global.sweep(q, d, DirectionFrame::map, 1.0).distance, 1e-9);
    Vec2 ga, gb;
    // Same cells, but the window's edge counts as an obstacle: equal where the field is not saturated by it.
    if (global.field().distance_and_gradient(q.position(), gb) < 1.0) {
      EXPECT_NEAR(local.distance_and_gradient(q.position(), ga), global.field().distance_and_gradient(q.position(), gb), 1e-5);
    }
    ++compared;
  }
  EXPECT_GT(compared, 100);
}

// The window's field is computed where a query reads it (not by an EDT each cycle): it must
// give exactly what the EDT over the same cells gives, live hits included.
void expect_window_field_is_the_edt(const LocalClearanceMap& local, std::mt19937& rng) {
  const int n = local.cells_per_side();
  const double res = local.config().resolution_m;
  const Vec2 o = local.window_origin();
  OccupancyGrid cells(n, n, res, Pose2{o.x, o.y, 0.0}, Cell::free);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c)
      if (local.is_obstacle(c, r)) cells.set(c, r, Cell::occupied);
  DistanceField edt;
  edt.build(cells, true, local.config().field_max_distance_m);
  std::uniform_real_distribution<double> u(0.0, n * res);
  for (int k = 0; k < 400; ++k) {
    // Random points, and vertices themselves (where the interpolation reads one sample).
    const Vec2 p = k % 4 == 0 ? o + Vec2{std::floor(u(rng) / res) * res, std::floor(u(rng) / res) * res} : o + Vec2{u(rng), u(rng)};
    Vec2 ga, gb;
    const double a = local.distance_and_gradient(p, ga), b = edt.distance_and_gradient(p, gb);
    ASSERT_EQ(a, b) << p.x << " " << p.y;
    ASSERT_EQ(ga.x, gb.x);
    ASSERT_EQ(ga.y, gb.y);
    ASSERT_EQ(local.distance(p), edt.distance(p));
  }
}

TEST(LocalClearanceMap, WindowFieldEqualsTheEdtOverTheSameCells) {
  const OccupancyGrid g = test::load_map("intel_lab");
  const Footprint fp;
  LocalClearanceMap local;
  local.configure(LocalClearanceConfig{}, fp, pepper_sensor_layout(), &g);
  // A world with boxes the prior does not know, so that the lasers add live hits.
  OccupancyGrid world = g;
  std::mt19937 rng(19);
  std::uniform_real_distribution<double> u(1.0, 28.0);
  for (int b = 0; b < 40; ++b) {
    int c = 0, r = 0;
    if (!world.world_to_cell({u(rng), u(rng)}, c, r)) continue;
    for (int dr = 0; dr < 4; ++dr)
      for (int dc = 0; dc < 4; ++dc)
        if (world.contains(c + dc, r + dr)) world.set(c + dc, r + dr, Cell::occupied);
  }
  int compared = 0;
  for (int k = 0; k < 40; ++k) {
    const Pose2 p{u(rng), u(rng), 0.3 * k};
    if (world.at_world(p.position()) != Cell::free) continue;
    ASSERT_EQ(local.update(k * 0.2, p, simulate(world, pepper_sensor_layout(), p, k * 0.2)), Status::ok);
    expect_window_field_is_the_edt(local, rng);
    ++compared;
  }
  EXPECT_GT(compared, 10);
}

// A free 10 x 10 m room (prior) and a "world" with a wall the prior does not know about.
struct Room {
  OccupancyGrid prior{200, 200, 0.05, Pose2{-5.0, -5.0, 0.0}, Cell::free};
  OccupancyGrid world = prior;
  Room() {
    for (int r = 0; r < 200; ++r) world.set(120, r, Cell::occupied);  // x in [1.0, 1.05]
  }
};

TEST(LocalClearanceMap, LaserHitsAppearDecayAndAreClearedByLaterBeams) {
  Room room;
  const SensorLayout layout = pepper_sensor_layout();
  const Footprint fp;
  LocalClearanceMap local;
  local.configure(no_sonar(), fp, layout, &room.prior);
  const Pose2 p{0.0, 0.0, 0.0};
  ASSERT_EQ(local.update(0.0, p, SensorFrame{}), Status::ok);
  EXPECT_TRUE(local.clearance(p).beyond_range);
  // The front laser sees the wall 1 m ahead: the front face (x = 0.18) is ~0.82 m from it.
  ASSERT_EQ(local.update(0.1, p, simulate(room.world, layout, p, 0.1)), Status::ok);
  EXPECT_GT(local.live_cells(), 5);
  const ClearanceResult c = local.clearance(p);
  ASSERT_FALSE(c.beyond_range);
  EXPECT_NEAR(c.distance, 0.82, 0.03);
  EXPECT_GT(c.direction.x, 0.9);
  const SweepResult s = local.sweep(p, {1.0, 0.0}, DirectionFrame::base, 2.0);
  EXPECT_TRUE(s.hit);
  EXPECT_NEAR(s.distance, c.distance, 0.02);
  EXPECT_FALSE(local.sweep(p, {-1.0, 0.0}, DirectionFrame::base, 2.0).hit);
  // Still there within the lifetime (no new frame), gone after it.
  ASSERT_EQ(local.update(1.5, p, SensorFrame{}), Status::ok);
  EXPECT_FALSE(local.clearance(p).beyond_range);
  ASSERT_EQ(local.update(2.2, p, SensorFrame{}), Status::ok);
  EXPECT_EQ(local.live_cells(), 0);
  EXPECT_TRUE(local.clearance(p).beyond_range);
  // Seen again, then the obstacle leaves (the person walked away): the next beams clear it.
  ASSERT_EQ(local.update(2.3, p, simulate(room.world, layout, p, 2.3)), Status::ok);
  EXPECT_GT(local.live_cells(), 5);
  ASSERT_EQ(local.update(2.4, p, simulate(room.prior, layout, p, 2.4)), Status::ok);
  EXPECT_EQ(local.live_cells(), 0);
  EXPECT_TRUE(local.clearance(p).beyond_range);
}

// What the lasers saw facing one way is still known when the base turns away from it: a hit
// where no laser looks now (Pepper's rear wedge) counts for unseen_hit_lifetime_s; where a
// laser looks, its beams renew or clear it as before.
TEST(LocalClearanceMap, AHitWhereNoLaserLooksIsRememberedUntilALaserLooksAgain) {
  Room room;
  const SensorLayout layout = pepper_sensor_layout();
  const LocalClearanceConfig cfg = no_sonar();
  LocalClearanceMap local;
  local.configure(cfg, Footprint{}, layout, &room.prior);
  const Pose2 facing{0.0, 0.0, 0.0}, turned{0.0, 0.0, kPi};
  // The unmapped wall 1 m ahead of the start (+x, map frame).
  const auto wall_known = [&](const Pose2& p) { return local.sweep(p, {1.0, 0.0}, DirectionFrame::map, 2.0).hit; };
  // Seen in place for unseen_min_seen_s (a moving person's legs would not be).
  for (double t = 0.1; t < 0.25 + cfg.unseen_min_seen_s; t += 0.15) {
    ASSERT_EQ(local.update(t, facing, simulate(room.world, layout, facing, t)), Status::ok);
  }
  ASSERT_TRUE(wall_known(turned));
  // Turned round, the wall lies in the rear wedge: past hit_lifetime_s it is still there.
  const double later = 0.7 + 0.5 * (cfg.hit_lifetime_s + cfg.unseen_hit_lifetime_s);
  ASSERT_EQ(local.update(later, turned, simulate(room.world, layout, turned, later)), Status::ok);
  EXPECT_TRUE(wall_known(turned)) << "forgotten where no laser looks";
  // Past its own lifetime it goes.
  const double gone = 0.8 + cfg.unseen_hit_lifetime_s;
  ASSERT_EQ(local.update(gone, turned, simulate(room.world, layout, turned, gone)), Status::ok);
  EXPECT_FALSE(wall_known(turned));
  // Seen again, then the wall is taken away: facing it, the beams clear it at once.
  ASSERT_EQ(local.update(gone + 0.1, facing, simulate(room.world, layout, facing, gone + 0.1)), Status::ok);
  ASSERT_TRUE(wall_known(facing));
  ASSERT_EQ(local.update(gone + 0.2, facing, simulate(room.prior, layout, facing, gone + 0.2)), Status::ok);
  EXPECT_FALSE(wall_known(facing));
  // Seen once only (a passer-by's legs sweep through), or with both lifetimes equal (the
  // behaviour before), the wall is forgotten behind the base.
  LocalClearanceMap glimpse;
  glimpse.configure(cfg, Footprint{}, layout, &room.prior);
  ASSERT_EQ(glimpse.update(0.1, facing, simulate(room.world, layout, facing, 0.1)), Status::ok);
  ASSERT_EQ(glimpse.update(later, turned, simulate(room.world, layout, turned, later)), Status::ok);
  EXPECT_FALSE(glimpse.sweep(turned, {1.0, 0.0}, DirectionFrame::map, 2.0).hit);
  LocalClearanceConfig forgetful = cfg;
  forgetful.unseen_hit_lifetime_s = forgetful.hit_lifetime_s;
  LocalClearanceMap old;
  old.configure(forgetful, Footprint{}, layout, &room.prior);
  ASSERT_EQ(old.update(0.1, facing, simulate(room.world, layout, facing, 0.1)), Status::ok);
  ASSERT_EQ(old.update(later, turned, simulate(room.world, layout, turned, later)), Status::ok);
  EXPECT_FALSE(old.sweep(turned, {1.0, 0.0}, DirectionFrame::map, 2.0).hit);
}

TEST(LocalClearanceMap, UnmappedSweepSeesOnlyWhatTheMapLacksAndOnlyWhileSeen) {
  // The same wall, once unknown to the prior (a person standing there) and once in it.
  Room room;
  const SensorLayout layout = pepper_sensor_layout();
  const Footprint fp;
  const Pose2 p{0.0, 0.0, 0.0};
  LocalClearanceMap unknown_wall, known_wall;
  unknown_wall.configure(no_sonar(), fp, layout, &room.prior);
  known_wall.configure(no_sonar(), fp, layout, &room.world);
  for (double t = 0.1; t < 1.05; t += 0.15) {
    ASSERT_EQ(unknown_wall.update(t, p, simulate(room.world, layout, p, t)), Status::ok);
    ASSERT_EQ(known_wall.update(t, p, simulate(room.world, layout, p, t)), Status::ok);
  }
  // Unknown to the map: in the lane ahead, at the clearance's distance, and seen for ~0.9 s.
  const SweepResult lane = unknown_wall.sweep_unmapped(p, {1.0, 0.0}, DirectionFrame::base, 1.5);
  ASSERT_TRUE(lane.hit);
  EXPECT_NEAR(lane.distance, unknown_wall.sweep(p, {1.0, 0.0}, DirectionFrame::base, 1.5).distance, 1e-9);
  EXPECT_GT(unknown_wall.unmapped_cells(), 5);
  EXPECT_NEAR(unknown_wall.unmapped_age(lane.obstacle_point, 0.15), 0.9, 0.01);
  EXPECT_FALSE(unknown_wall.sweep_unmapped(p, {1.0, 0.0}, DirectionFrame::base, 0.5).hit) << "beyond the zone";
  EXPECT_FALSE(unknown_wall.sweep_unmapped(p, {-1.0, 0.0}, DirectionFrame::base, 1.5).hit);
  // In the map: the clearance sees it, the unmapped lane does not (no stop for mapped walls).
  EXPECT_TRUE(known_wall.sweep(p, {1.0, 0.0}, DirectionFrame::base, 1.5).hit);
  EXPECT_FALSE(known_wall.sweep_unmapped(p, {1.0, 0.0}, DirectionFrame::base, 1.5).hit);
  EXPECT_EQ(known_wall.unmapped_cells(), 0);
  EXPECT_EQ(known_wall.unmapped_age(lane.obstacle_point, 0.15), 0.0);
  // Not seen any more (no frames): the clearance keeps it for hit_lifetime_s, the unmapped
  // lane only for unmapped_recent_s.
  ASSERT_EQ(unknown_wall.update(1.0 + 0.9 * no_sonar().unmapped_recent_s, p, SensorFrame{}), Status::ok);
  EXPECT_TRUE(unknown_wall.sweep_unmapped(p, {1.0, 0.0}, DirectionFrame::base, 1.5).hit);
  ASSERT_EQ(unknown_wall.update(1.0 + 1.1 * no_sonar().unmapped_recent_s, p, SensorFrame{}), Status::ok);
  EXPECT_FALSE(unknown_wall.sweep_unmapped(p, {1.0, 0.0}, DirectionFrame::base, 1.5).hit);
  EXPECT_TRUE(unknown_wall.sweep(p, {1.0, 0.0}, DirectionFrame::base, 1.5).hit);
  // Seen again after it decayed: its age starts afresh.
  ASSERT_EQ(unknown_wall.update(3.5, p, simulate(room.world, layout, p, 3.5)), Status::ok);
  EXPECT_NEAR(unknown_wall.unmapped_age(lane.obstacle_point, 0.15), 0.0, 1e-9);
}

// Range noise at an obstacle's edge: a beam reads past a hit once, then hits it again. The age
// (has it just appeared?) starts afresh; the hold (has it stood there?) keeps its first sighting,
// within kRehitGraceS; a longer gap starts the hold afresh too.
TEST(LocalClearanceMap, ARangeFlickerKeepsTheHoldButNotTheAge) {
  Room room;
  const SensorLayout layout = pepper_sensor_layout();
  const Pose2 p{0.0, 0.0, 0.0};
  LocalClearanceMap m;
  m.configure(no_sonar(), Footprint{}, layout, &room.prior);
  double t = 0.1;
  for (; t < 3.05; t += 0.15) ASSERT_EQ(m.update(t, p, simulate(room.world, layout, p, t)), Status::ok);
  const SweepResult lane = m.sweep_unmapped(p, {1.0, 0.0}, DirectionFrame::base, 1.5);
  ASSERT_TRUE(lane.hit);
  ASSERT_GT(m.unmapped_held_s(lane.obstacle_point, 0.15), 2.5);
  // One frame whose front beams all read 0.3 m past the wall (their hits cleared), then the wall.
  const auto past = [&](double stamp) {
    SensorFrame f = simulate(room.world, layout, p, stamp);
    for (int b = 0; b < f.lasers[0].value.beam_count; ++b) f.lasers[0].value.ranges[static_cast<std::size_t>(b)] += 0.3f;
    return f;
  };
  ASSERT_EQ(m.update(t, p, past(t)), Status::ok);
  t += 0.15;
  ASSERT_EQ(m.update(t, p, simulate(room.world, layout, p, t)), Status::ok);
  EXPECT_LT(m.unmapped_age(lane.obstacle_point, 0.15), 0.2) << "the age says it reappeared";
  EXPECT_GT(m.unmapped_held_s(lane.obstacle_point, 0.15), 2.5) << "the hold says it stood there";
  // Cleared for longer than the grace: the hold starts afresh as well.
  t += 0.15;
  ASSERT_EQ(m.update(t, p, past(t)), Status::ok);
  t += kRehitGraceS + 0.2;
  ASSERT_EQ(m.update(t, p, simulate(room.world, layout, p, t)), Status::ok);
  EXPECT_LT(m.unmapped_held_s(lane.obstacle_point, 0.15), 0.2);
}

// Obstacle cells of the window whose centre has this x (a wall column).
int column_cells(const LocalClearanceMap& m, double x_centre) {
  int n = 0;
  for (int r = 0; r < m.cells_per_side(); ++r)
    for (int c = 0; c < m.cells_per_side(); ++c)
      if (m.is_obstacle(c, r) && std::fabs(m.window_origin().x + (c + 0.5) * 0.05 - x_centre) < 1e-6) ++n;
  return n;
}

TEST(LocalClearanceMap, HitsStayInPlaceWhileTheWindowRolls) {
  Room room;
  const SensorLayout layout = pepper_sensor_layout();
  LocalClearanceConfig cfg = no_sonar();
  cfg.hit_lifetime_s = 100.0;
  cfg.unseen_hit_lifetime_s = 100.0;
  cfg.clear_along_beams = false;
  LocalClearanceMap local;
  local.configure(cfg, Footprint{}, layout, &room.prior);
  const Pose2 p{0.0, 0.0, 0.0};
  ASSERT_EQ(local.update(0.0, p, simulate(room.world, layout, p, 0.0)), Status::ok);
  const int seen = local.live_cells();
  ASSERT_GT(seen, 5);
  EXPECT_EQ(column_cells(local, 1.025), seen);
  // Backing away 1.7 m along -x: the wall (2.7 m ahead) is still inside the 6 m window.
  const Pose2 q{-1.7, 0.1, 0.0};
  ASSERT_EQ(local.update(0.5, q, SensorFrame{}), Status::ok);
  EXPECT_NE(local.window_origin(), Vec2{});
  EXPECT_EQ(local.live_cells(), seen);
  EXPECT_EQ(column_cells(local, 1.025), seen);
  // Far enough that the wall leaves the window, the robot sees another wall exactly one window
  // width (120 cells) further: its hits take over the ring-buffer slots of the first wall.
  const Pose2 far{-3.5, 0.0, kPi};
  ASSERT_EQ(local.update(1.0, far, SensorFrame{}), Status::ok);
  EXPECT_EQ(local.live_cells(), 0);
  OccupancyGrid world2 = room.prior;
  for (int r = 0; r < 200; ++r) world2.set(0, r, Cell::occupied);  // x in [-5.0, -4.95]
  ASSERT_EQ(local.update(1.1, far, simulate(world2, layout, far, 1.1)), Status::ok);
  EXPECT_GT(local.live_cells(), 5);
  EXPECT_EQ(column_cells(local, -4.975), local.live_cells());
  // Back at the start: the first wall's overwritten slots must not come back as ghosts; what is
  // left of it (slots not reused) is exactly where it was.
  ASSERT_EQ(local.update(1.5, p, SensorFrame{}), Status::ok);
  EXPECT_LT(local.live_cells(), seen);
  for (int r = 0; r < local.cells_per_side(); ++r) {
    for (int c = 0; c < local.cells_per_side(); ++c) {
      if (!local.is_obstacle(c, r)) continue;
      const double x = local.window_origin().x + (c + 0.5) * 0.05;
      EXPECT_NEAR(x, 1.025, 1e-6) << c << " " << r;
    }
  }
}

// The window's prior part is carried along when the window rolls a few cells and redone only in
// the strips that enter it: after any sequence of rolls (a cell, diagonally, back, many cells,
// off the map's edge) the window equals one set up afresh at the same pose, prior cells, unmapped
// hits and the planner's live obstacles alike.
TEST(LocalClearanceMap, RolledWindowEqualsAFreshOne) {
  std::mt19937 rng(7);
  OccupancyGrid prior(240, 200, 0.05, Pose2{-6.0, -5.0, 0.0}, Cell::free);
  std::uniform_int_distribution<int> col(0, 239), row(0, 199);
  for (int k = 0; k < 600; ++k) prior.set(col(rng), row(rng), Cell::occupied);
  for (int k = 0; k < 200; ++k) prior.set(col(rng), row(rng), Cell::unknown);
  OccupancyGrid world = prior;  // the prior plus obstacles it lacks
  for (int k = 0; k < 400; ++k) world.set(col(rng), row(rng), Cell::occupied);
  const SensorLayout layout = pepper_sensor_layout();
  for (const bool unknown_is_obstacle : {false, true}) {
    LocalClearanceConfig cfg = no_sonar();
    cfg.unknown_is_obstacle = unknown_is_obstacle;
    LocalClearanceMap rolled;
    rolled.configure(cfg, Footprint{}, layout, &prior);
    const std::vector<Pose2> path = {{0.0, 0.0, 0.0},   {0.05, 0.0, 0.1},  {0.1, 0.05, 0.2},   {0.07, 0.02, 0.3},
                                     {-0.3, 0.4, 1.0},  {-0.3, -0.6, 2.0}, {1.9, -0.6, -1.0},  {1.9, 2.5, 0.5},
                                     {5.5, 4.8, 2.5},   {5.3, 4.6, -2.0},  {-2.0, -1.0, 0.0}, {-2.04, -1.06, 0.7}};
    double t = 0.0;
    for (const Pose2& p : path) {
      // Hits older than their lifetime are gone from both; the roll itself saw no beams.
      t += cfg.unseen_hit_lifetime_s + 1.0;
      ASSERT_EQ(rolled.update(t - 0.5, p, SensorFrame{}), Status::ok);
      const SensorFrame seen = simulate(world, layout, p, t);
      ASSERT_EQ(rolled.update(t, p, seen), Status::ok);
      LocalClearanceMap fresh;
      fresh.configure(cfg, Footprint{}, layout, &prior);
      ASSERT_EQ(fresh.update(t, p, seen), Status::ok);
      ASSERT_EQ(rolled.window_origin(), fresh.window_origin());
      EXPECT_EQ(rolled.live_cells(), fresh.live_cells());
      EXPECT_EQ(rolled.unmapped_cells(), fresh.unmapped_cells());
      EXPECT_GT(fresh.unmapped_cells(), 0);
      for (int r = 0; r < fresh.cells_per_side(); ++r)
        for (int c = 0; c < fresh.cells_per_side(); ++c) ASSERT_EQ(rolled.is_obstacle(c, r), fresh.is_obstacle(c, r)) << c << " " << r;
      for (const double gap : {0.0, 0.15, 0.5}) {
        LiveObstacles a, b;
        rolled.live_obstacles(a, gap);
        fresh.live_obstacles(b, gap);
        ASSERT_EQ(a.count, b.count) << gap;
        for (int i = 0; i < a.count; ++i) EXPECT_EQ(a.points[static_cast<std::size_t>(i)], b.points[static_cast<std::size_t>(i)]);
      }
      for (int k = 0; k < 8; ++k) {
        const Vec2 d{std::cos(k * kPi / 4), std::sin(k * kPi / 4)};
        EXPECT_EQ(rolled.sweep_unmapped(p, d, DirectionFrame::map, 2.0).distance, fresh.sweep_unmapped(p, d, DirectionFrame::map, 2.0).distance);
        EXPECT_EQ(rolled.clearance(p).distance, fresh.clearance(p).distance);
      }
    }
  }
}

TEST(LocalClearanceMap, SonarEchoMarksItsArc) {
  Room room;
  SensorLayout layout = pepper_sensor_layout();
  LocalClearanceMap local;
  local.configure(LocalClearanceConfig{}, Footprint{}, layout, &room.prior);
  SensorFrame f;
  f.sonars[0].stamp = 0.0;
  f.sonars[0].value.range = 0.8f;  // front sonar at x = 0.07: arc at 0.87 m ahead
  ASSERT_EQ(local.update(0.0, {0, 0, 0}, f), Status::ok);
  EXPECT_GT(local.live_cells(), 10);
  EXPECT_TRUE(local.is_obstacle_at({0.0699 + 0.8, 0.0}));
  const ClearanceResult c = local.clearance({0, 0, 0});
  EXPECT_LT(c.distance, 0.8 + 0.07 - 0.18 + 0.01);
}

TEST(LocalClearanceMap, PressedBumperMarksContactAtTheShell) {
  Room room;
  LocalClearanceMap local;
  local.configure(LocalClearanceConfig{}, Footprint{}, pepper_sensor_layout(), &room.prior);
  SensorFrame f;
  f.contacts.stamp = 0.0;
  f.contacts.value.bumpers[2] = true;  // back bumper at (-0.251, 0), facing backwards
  ASSERT_EQ(local.update(0.0, {0, 0, 0}, f), Status::ok);
  EXPECT_EQ(local.live_cells(), 1);
  const ClearanceResult c = local.clearance({0, 0, 0});
  EXPECT_LT(c.distance, 0.01);  // touching (the cell overlaps the rear corner) or nearly
  EXPECT_LT(c.direction.x, -0.5);
  EXPECT_LT(local.sweep({0, 0, 0}, {-1.0, 0.0}, DirectionFrame::base, 1.0).distance, 0.01);
  EXPECT_FALSE(local.sweep({0, 0, 0}, {1.0, 0.0}, DirectionFrame::base, 1.0).hit);
}

TEST(LocalClearanceMap, InvalidInputsAreReported) {
  LocalClearanceMap local;
  EXPECT_EQ(local.update(0.0, {0, 0, 0}, SensorFrame{}), Status::not_configured);
  EXPECT_TRUE(local.in_collision({0, 0, 0}));
  Room room;
  const SensorLayout layout = pepper_sensor_layout();
  local.configure(LocalClearanceConfig{}, Footprint{}, layout, nullptr);
  EXPECT_EQ(local.update(std::nan(""), {0, 0, 0}, SensorFrame{}), Status::input_invalid_time);
  EXPECT_EQ(local.update(0.0, {std::nan(""), 0, 0}, SensorFrame{}), Status::input_invalid_odometry);
  SensorFrame f = simulate(room.world, layout, {0, 0, 0}, 0.1);
  f.lasers[1].value.ranges[3] = std::nanf("");
  EXPECT_EQ(local.update(0.1, {0, 0, 0}, f), Status::input_invalid_laser);
  EXPECT_GT(local.live_cells(), 5);  // the valid front laser still counted
  f.lasers[0].stamp = 0.2;
  f.lasers[0].value.beam_count = 7;
  EXPECT_EQ(local.update(0.2, {0, 0, 0}, f), Status::input_invalid_laser);
  SensorFrame s;
  s.sonars[1].stamp = 0.3;
  s.sonars[1].value.range = -1.0f;
  EXPECT_EQ(local.update(0.3, {0, 0, 0}, s), Status::input_invalid_sonar);
  LocalClearanceConfig bad;
  bad.query_range_m = 5.0;
  EXPECT_FALSE(check(bad).empty());
  EXPECT_THROW(local.configure(bad, Footprint{}, layout, nullptr), InputError);
}

}  // namespace
}  // namespace walkmate
