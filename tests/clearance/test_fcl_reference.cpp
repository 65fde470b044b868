// The analytic exact queries against raw FCL (fcl::Convex prism vs fcl::OcTree), and the FCL
// pitfalls of docs/ARCHITECTURE.md, each reproduced on raw FCL and shown handled by the reference wrapper.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "reference/fcl_octree_reference.hpp"
#include "clearance/map_fixtures.hpp"
#include "clearance/polygon_box.hpp"
#include "clearance/polygon_brute_force.hpp"
#include "walkmate/clearance/footprint_clearance.hpp"

namespace walkmate {
namespace {

using clearance_detail::FclOctreeReference;
using clearance_detail::OctreeBuildOptions;

// A 12 x 12 m piece of the Intel lab (octree building over the whole map takes seconds).
const OccupancyGrid& lab() {
  static const OccupancyGrid g = test::crop(test::load_map("intel_lab"), 150, 150, 240, 240);
  return g;
}

struct Fixture {
  Footprint fp;
  FootprintClearance ours;
  FclOctreeReference fcl;
  Fixture() {
    ClearanceConfig cfg;
    cfg.query_range_m = 1.0;
    ours.configure(lab(), fp, cfg);
    OctreeBuildOptions o;
    o.prune = false;  // one box per cell: penetration depths comparable per cell
    fcl.build(lab(), fp, o);
  }
};
const Fixture& fixture() {
  static const Fixture f;
  return f;
}

// Poses at least 1.6 m inside the crop, so the crop's outside (an obstacle for walkmate, nothing
// for the octree) never is the nearest obstacle.
std::vector<Pose2> poses(int n, std::uint32_t seed, bool free_only) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(1.6, 12.0 - 1.6), yaw(-kPi, kPi);
  std::vector<Pose2> out;
  while (static_cast<int>(out.size()) < n) {
    const Vec2 p = lab().map_T_grid().transform({u(rng), u(rng)});
    if (free_only && lab().at_world(p) != Cell::free) continue;
    out.push_back({p.x, p.y, yaw(rng)});
  }
  return out;
}

Pose2 find_pose(bool colliding, std::uint32_t seed) {
  for (const Pose2& p : poses(2000, seed, !colliding)) {
    const ClearanceResult r = fixture().ours.clearance(p);
    if (r.beyond_range) continue;
    if (colliding ? (r.distance < -0.02) : (r.distance > 0.05 && r.distance < 0.5)) return p;
  }
  ADD_FAILURE() << "no pose found";
  return {};
}

TEST(FclReference, AnalyticClearanceEqualsRawFclOctree) {
  const Fixture& f = fixture();
  int separated = 0, contacts = 0;
  double worst_sep = 0.0, worst_pd = 0.0;
  std::vector<Pose2> all = poses(300, 61, true);
  for (const Pose2& p : poses(100, 62, false)) all.push_back(p);
  for (const Pose2& p : all) {
    const ClearanceResult a = f.ours.clearance(p);
    if (a.beyond_range) continue;
    const ClearanceResult b = f.fcl.distance(p);
    SCOPED_TRACE(std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.yaw));
    ASSERT_EQ(f.fcl.collide(p), a.in_collision);
    ASSERT_EQ(b.in_collision, a.in_collision);
    if (a.in_collision) {
      ++contacts;
      // FCL's contact depth (libccd MPR) is not the minimal translational depth that walkmate
      // computes exactly: checked here against the brute force over sampled directions, while
      // FCL only has to agree on the contact and be in the same range.
      if (contacts % 3 == 0) {
        const test::BruteResult bf = test::brute_clearance(lab(), f.fp, p, 1.5, true);
        ASSERT_NEAR(a.distance, bf.signed_distance, 1e-3);
      }
      ASSERT_LT(b.distance, 0.0);
      ASSERT_NEAR(b.distance, a.distance, 0.15);
      worst_pd = std::max(worst_pd, std::fabs(b.distance - a.distance));
    } else {
      ++separated;
      ASSERT_NEAR(b.distance, a.distance, 1e-4);
      worst_sep = std::max(worst_sep, std::fabs(b.distance - a.distance));
      // FCL's witness pair realises the same distance; its robot point lies on the footprint.
      ASSERT_NEAR(norm(b.obstacle_point - b.robot_point), a.distance, 1e-4);
      clearance_detail::PlacedPolygon poly;
      clearance_detail::place(f.fp, lab().map_T_grid().inverse() * p, poly);
      Vec2 nearest;
      ASSERT_LT(clearance_detail::point_distance(poly, lab().map_T_grid().inverse_transform(b.robot_point), nearest), 1e-4);
    }
  }
  EXPECT_GT(separated, 100);
  EXPECT_GT(contacts, 20);
  ::testing::Test::RecordProperty("worst_separation_diff_m", std::to_string(worst_sep));
  ::testing::Test::RecordProperty("worst_penetration_diff_m", std::to_string(worst_pd));
  std::printf("separated %d (worst diff %.3g m), contacts %d (FCL MPR depth differs by up to %.3g m)\n", separated,
              worst_sep, contacts, worst_pd);
}

TEST(FclPitfalls, StaleInnerNodesOfALazyOctreeHideObstacles) {
  // Inserted with lazy evaluation and never updated, every inner node keeps log-odds 0, which
  // FCL's OcTree reads as free: it prunes the whole tree and reports no contact at all.
  FclOctreeReference stale;
  OctreeBuildOptions o;
  o.lazy = true;
  o.update_inner = false;
  stale.build(lab(), fixture().fp, o);
  EXPECT_EQ(stale.octree().getRoot()->getLogOdds(), 0.0f);
  const Pose2 p = find_pose(true, 71);
  EXPECT_TRUE(fixture().ours.in_collision(p));
  EXPECT_FALSE(stale.collide(p));           // the pitfall
  EXPECT_TRUE(fixture().fcl.collide(p));    // updateInnerOccupancy() before queries fixes it
  EXPECT_GT(fixture().fcl.octree().getRoot()->getLogOdds(), 0.0f);
}

TEST(FclPitfalls, ReusedDistanceResultKeepsTheOldMinimum) {
  const Fixture& f = fixture();
  const Pose2 near_pose = find_pose(false, 72);
  const double near_d = f.ours.clearance(near_pose).distance;
  Pose2 far_pose;
  for (const Pose2& p : poses(2000, 73, true)) {
    const ClearanceResult r = f.ours.clearance(p);
    if (!r.beyond_range && r.distance > near_d + 0.2) {
      far_pose = p;
      break;
    }
  }
  fcl::DistanceRequestd request(true, true);
  fcl::DistanceResultd result;
  const fcl::CollisionObjectd a = f.fcl.robot_object(near_pose);
  fcl::distance(&a, &f.fcl.tree_object(), request, result);
  EXPECT_NEAR(result.min_distance, near_d, 1e-4);
  const fcl::CollisionObjectd b = f.fcl.robot_object(far_pose);
  fcl::distance(&b, &f.fcl.tree_object(), request, result);  // not cleared: the pitfall
  EXPECT_NEAR(result.min_distance, near_d, 1e-4);
  result.clear();
  fcl::distance(&b, &f.fcl.tree_object(), request, result);
  EXPECT_NEAR(result.min_distance, f.ours.clearance(far_pose).distance, 1e-4);
  // The wrapper uses a fresh result per query.
  EXPECT_NEAR(f.fcl.distance(near_pose).distance, near_d, 1e-4);
  EXPECT_NEAR(f.fcl.distance(far_pose).distance, f.ours.clearance(far_pose).distance, 1e-4);
}

TEST(FclPitfalls, UnsignedDistanceIsMinusOneInContact) {
  const Fixture& f = fixture();
  const Pose2 p = find_pose(true, 74);
  const fcl::CollisionObjectd robot = f.fcl.robot_object(p);
  fcl::DistanceRequestd unsigned_request(true, false);
  fcl::DistanceResultd r1;
  fcl::distance(&robot, &f.fcl.tree_object(), unsigned_request, r1);
  EXPECT_EQ(r1.min_distance, -1.0);  // no depth information at all
  fcl::DistanceRequestd signed_request(true, true);
  fcl::DistanceResultd r2;
  fcl::distance(&robot, &f.fcl.tree_object(), signed_request, r2);
  const ClearanceResult ours = f.ours.clearance(p);
  EXPECT_LT(ours.distance, -0.02);
  // Raw signed distance on an octree is the depth of the first contact found, never deeper than
  // the deepest one; the wrapper collects all contacts and agrees with walkmate.
  EXPECT_LT(r2.min_distance, 0.0);
  EXPECT_GE(r2.min_distance, ours.distance - 1e-3);
  EXPECT_LE(f.fcl.distance(p).distance, ours.distance + 1e-3);  // MPR depth: never shallower
}

TEST(FclPitfalls, NearestPointsAreSortedByWhichLiesOnTheFootprint) {
  const Fixture& f = fixture();
  clearance_detail::PlacedPolygon poly;
  int swapped_raw = 0, n = 0;
  for (const Pose2& p : poses(300, 75, true)) {
    const ClearanceResult ours = f.ours.clearance(p);
    if (ours.beyond_range || ours.in_collision) continue;
    clearance_detail::place(f.fp, lab().map_T_grid().inverse() * p, poly);
    const fcl::CollisionObjectd robot = f.fcl.robot_object(p);
    // Both argument orders of raw FCL: nearest_points[i] is documented to belong to object i.
    for (const bool robot_first : {true, false}) {
      fcl::DistanceRequestd request(true, true);
      fcl::DistanceResultd r;
      if (robot_first) {
        fcl::distance(&robot, &f.fcl.tree_object(), request, r);
      } else {
        fcl::distance(&f.fcl.tree_object(), &robot, request, r);
      }
      const int robot_index = robot_first ? 0 : 1;
      Vec2 near;
      const Vec2 claimed{r.nearest_points[robot_index].x(), r.nearest_points[robot_index].y()};
      if (clearance_detail::point_distance(poly, claimed, near) > 1e-4) ++swapped_raw;
      ++n;
    }
    // The wrapper's robot point is on the footprint whatever FCL did.
    const ClearanceResult w = f.fcl.distance(p);
    Vec2 near;
    ASSERT_LT(clearance_detail::point_distance(poly, lab().map_T_grid().inverse_transform(w.robot_point), near), 1e-4);
  }
  EXPECT_GT(n, 100);
  ::testing::Test::RecordProperty("raw_fcl_swapped_nearest_points", swapped_raw);
  ::testing::Test::RecordProperty("raw_fcl_queries", n);
}

TEST(FclPrism, MatchesTheFootprintExtents) {
  const Footprint fp;
  const auto prism = clearance_detail::make_prism(fp);
  prism->computeLocalAABB();
  EXPECT_NEAR(prism->aabb_local.min_.x(), -0.25, 1e-12);
  EXPECT_NEAR(prism->aabb_local.max_.x(), 0.18, 1e-12);
  EXPECT_NEAR(prism->aabb_local.max_.y(), 0.237, 1e-12);
  EXPECT_NEAR(prism->aabb_local.min_.z(), 0.027, 1e-12);
  EXPECT_NEAR(prism->aabb_local.max_.z(), 0.385, 1e-12);
  EXPECT_NEAR(prism->computeVolume(), fp.area() * (0.385 - 0.027), 1e-9);
}

}  // namespace
}  // namespace walkmate
