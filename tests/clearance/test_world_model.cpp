// local_clearance.world_model = octomap: every reading goes into the OctoMap and the window
// follows the columns OctoMap's change detection (and the frame's hits) report. What was seen
// facing one way is known driving the other; beams clear a removed obstacle; the incremental
// window equals one rebuilt from the whole tree; invalid readings are rejected with a status.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "clearance/map_fixtures.hpp"
#include "perception/octomap_world.hpp"
#include "walkmate/clearance/local_clearance_map.hpp"

namespace walkmate {
namespace {

using test::simulate;

// A free 10 x 10 m floor around the origin.
OccupancyGrid open_floor() { return OccupancyGrid(200, 200, 0.05, Pose2{-5.0, -5.0, 0.0}, Cell::free); }

void put_box(OccupancyGrid& g, Vec2 lo, Vec2 hi, Cell c = Cell::occupied) {
  for (double y = lo.y + 0.025; y < hi.y; y += 0.05)
    for (double x = lo.x + 0.025; x < hi.x; x += 0.05) {
      int col = 0, row = 0;
      if (g.world_to_cell({x, y}, col, row)) g.set(col, row, c);
    }
}

LocalClearanceConfig octomap_config() {
  LocalClearanceConfig c;
  c.world_model = WorldModel::octomap;
  c.use_sonars = false;  // the lasers' geometry alone, so that each test knows who sees what
  return c;
}

struct Window {
  SensorLayout layout = pepper_sensor_layout();
  LocalClearanceMap map;
  double now = 0.0;
  explicit Window(const LocalClearanceConfig& c) { map.configure(c, Footprint{}, layout, nullptr); }
  // Laser frames (Pepper's rate) of `world` seen from `pose` for `seconds`.
  Status look(const OccupancyGrid& world, const Pose2& pose, double seconds) {
    Status s = Status::ok;
    for (const double end = now + seconds; now < end - 1e-9;) {
      now += 0.15;
      s = map.update(now, pose, simulate(world, layout, pose, now));
    }
    return s;
  }
};

TEST(WorldModel, SeenFacingOneWayIsKnownDrivingTheOther) {
  OccupancyGrid world = open_floor();
  put_box(world, {1.0, -0.1}, {1.2, 0.1});
  Window w(octomap_config());
  w.look(world, Pose2{0.0, 0.0, 0.0}, 1.5);
  ASSERT_TRUE(w.map.is_obstacle_at({1.02, 0.0}));
  // Turned round: the box sits in the rear wedge no laser covers. Past hit_lifetime_s it is
  // still there (not seeing it is no evidence that it left) ...
  w.look(world, Pose2{0.0, 0.0, kPi}, 5.0);
  EXPECT_TRUE(w.map.is_obstacle_at({1.02, 0.0}));
  EXPECT_GE(w.map.world_model()->probability({1.02, 0.0}, 0.034), 0.5);
  // ... and forgotten once unseen_hit_lifetime_s has passed since the last hit.
  w.look(world, Pose2{0.0, 0.0, kPi}, 6.0);
  EXPECT_FALSE(w.map.is_obstacle_at({1.02, 0.0}));
  EXPECT_LT(w.map.world_model()->probability({1.02, 0.0}, 0.034), 0.0);  // deleted: unknown
}

TEST(WorldModel, BeamsClearARemovedObstacle) {
  OccupancyGrid world = open_floor();
  put_box(world, {1.0, -0.1}, {1.2, 0.1});
  Window w(octomap_config());
  const Pose2 pose{0.0, 0.0, 0.0};
  w.look(world, pose, 1.5);
  ASSERT_TRUE(w.map.is_obstacle_at({1.02, 0.0}));
  put_box(world, {1.0, -0.1}, {1.2, 0.1}, Cell::free);
  // One beam through a cell seen occupied for long does not erase it (log-odds) ...
  w.look(world, pose, 0.15);
  EXPECT_TRUE(w.map.is_obstacle_at({1.02, 0.0}));
  // ... a few do, well before the hit would have decayed (hit_lifetime_s = 2 s).
  w.look(world, pose, 0.45);
  EXPECT_FALSE(w.map.is_obstacle_at({1.02, 0.0}));
  EXPECT_LT(w.map.world_model()->probability({1.02, 0.0}, 0.034), 0.5);
}

// Whether any band voxel of the window cell is occupied in the tree.
bool column_occupied(const perception_detail::OctomapWorld& tree, Vec2 p, const SensorLayout& layout, double res) {
  for (double z = layout.band_min_z_m + 0.5 * res; z < layout.band_max_z_m; z += res)
    if (tree.probability(p, z) >= 0.5) return true;
  return false;
}

TEST(WorldModel, TheWindowFollowsOnlyTheChangedCellsAndEqualsTheTree) {
  OccupancyGrid world = open_floor();
  put_box(world, {-5.0, 1.0}, {5.0, 1.1});  // a wall on the left
  put_box(world, {1.0, -0.2}, {1.2, 0.0});
  Window w(octomap_config());
  const Pose2 pose{0.0, 0.0, 0.0};
  w.look(world, pose, 1.5);
  const perception_detail::OctomapWorld& tree = *w.map.world_model();
  // Steady state: the same scene again changes no voxel's state, only renews the hits.
  w.look(world, pose, 0.15);
  EXPECT_EQ(tree.changed_voxels(), 0u);
  for (const perception_detail::ColumnEvent& e : tree.events()) EXPECT_TRUE(e.hit && e.occupied);
  // The box moves 0.4 m to the side: the changed columns are where it was and where it is.
  put_box(world, {1.0, -0.2}, {1.2, 0.0}, Cell::free);
  put_box(world, {1.0, 0.2}, {1.2, 0.4});
  int state_events = 0;
  for (int k = 0; k < 4; ++k) {
    w.look(world, pose, 0.15);
    if (k == 0) {
      EXPECT_GT(tree.changed_voxels(), 0u);
    }
    for (const perception_detail::ColumnEvent& e : tree.events()) {
      if (e.hit) continue;
      ++state_events;
      const Vec2 p{(static_cast<double>(e.gx) + 0.5) * 0.05, (static_cast<double>(e.gy) + 0.5) * 0.05};
      const bool near_box = p.x > 0.9 && p.x < 1.3 && p.y > -0.3 && p.y < 0.5;
      EXPECT_TRUE(near_box) << "column (" << p.x << ", " << p.y << ") changed state";
    }
  }
  EXPECT_GT(state_events, 0);
  // The incrementally kept window is the tree's band projected, cell for cell.
  const int n = w.map.cells_per_side();
  const Vec2 o = w.map.window_origin();
  int occupied = 0;
  for (int row = 0; row < n; ++row)
    for (int col = 0; col < n; ++col) {
      const Vec2 p = o + Vec2{(col + 0.5) * 0.05, (row + 0.5) * 0.05};
      const bool tree_says = column_occupied(tree, p, w.layout, 0.05);
      occupied += tree_says ? 1 : 0;
      ASSERT_EQ(w.map.is_obstacle(col, row), tree_says) << "cell (" << p.x << ", " << p.y << ")";
    }
  EXPECT_GT(occupied, 10);
}

TEST(WorldModel, NonFiniteReadingsAreRejectedWithAStatus) {
  OccupancyGrid world = open_floor();
  put_box(world, {1.0, -0.1}, {1.2, 0.1});
  LocalClearanceConfig c = octomap_config();
  c.use_sonars = true;
  Window w(c);
  const Pose2 pose{0.0, 0.0, 0.0};
  w.look(world, pose, 0.6);
  const std::size_t leaves = w.map.world_model()->leaf_count();
  const int live = w.map.live_cells();
  for (const float bad : {std::numeric_limits<float>::quiet_NaN(), -std::numeric_limits<float>::infinity()}) {
    w.now += 0.15;
    SensorFrame f = simulate(world, w.layout, pose, w.now);
    f.lasers[0].value.ranges[7] = bad;
    f.lasers[1] = f.lasers[2] = Stamped<LaserFrame>{};  // the front laser's frame alone
    EXPECT_EQ(w.map.update(w.now, pose, f), Status::input_invalid_laser);
  }
  w.now += 0.15;
  SensorFrame f;
  f.sonars[0] = stamped(w.now, SonarReading{std::numeric_limits<float>::quiet_NaN()});
  EXPECT_EQ(w.map.update(w.now, pose, f), Status::input_invalid_sonar);
  EXPECT_EQ(w.map.world_model()->leaf_count(), leaves);  // the front laser's rejected frames touched nothing
  EXPECT_EQ(w.map.live_cells(), live);
  // +inf is a laser's "no return": valid, it carves the beam free up to the range.
  w.now += 0.15;
  SensorFrame inf = simulate(world, w.layout, pose, w.now);
  for (int b = 0; b < inf.lasers[0].value.beam_count; ++b) inf.lasers[0].value.ranges[static_cast<std::size_t>(b)] = std::numeric_limits<float>::infinity();
  EXPECT_EQ(w.map.update(w.now, pose, inf), Status::ok);
  EXPECT_LT(w.map.world_model()->probability({2.5, 0.0}, 0.034), 0.5);
  EXPECT_GE(w.map.world_model()->probability({2.5, 0.0}, 0.034), 0.0);  // seen: free, not unknown
}

// A firing infrared spot does not say where on its axis the obstacle is: only with
// use_infrared does its axis go into the OctoMap, up to a cell off the shell.
TEST(WorldModel, InfraredGoesInOnlyWhenAsked) {
  const OccupancyGrid world = open_floor();
  for (const bool use : {false, true}) {
    LocalClearanceConfig c = octomap_config();
    c.use_infrared = use;
    Window w(c);
    const Pose2 pose{0.0, 0.0, 0.0};
    for (int k = 0; k < 10; ++k) {
      w.now += 0.02;
      SensorFrame f;
      ContactSensors spots;
      spots.infrared[0] = true;
      f.contacts = stamped(w.now, spots);
      EXPECT_EQ(w.map.update(w.now, pose, f), Status::ok);
    }
    const Pose2 spot = pose * w.layout.infrared[0].base_T_sensor;
    const Vec2 near_shell = spot.position() + spot.rotate_vector({0.1, 0.0});
    EXPECT_EQ(w.map.is_obstacle_at(near_shell), use) << "use_infrared " << use;
  }
}

}  // namespace
}  // namespace walkmate
