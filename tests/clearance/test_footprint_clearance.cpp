// The exact footprint queries over the real maps against brute force (segment geometry over
// every obstacle cell square) and against raw FCL (convex prism vs fcl::OcTree).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "clearance/map_fixtures.hpp"
#include "clearance/polygon_box.hpp"
#include "clearance/polygon_brute_force.hpp"
#include "walkmate/clearance/footprint_clearance.hpp"

namespace walkmate {
namespace {

// Poses: mostly in free cells (near walls is where it matters), some anywhere (deep contact).
std::vector<Pose2> sample_poses(const OccupancyGrid& g, int n, std::uint32_t seed, double border_m = 0.0) {
  std::mt19937 rng(seed);
  const double res = g.resolution();
  std::uniform_real_distribution<double> ux(border_m, g.width() * res - border_m), uy(border_m, g.height() * res - border_m);
  std::uniform_real_distribution<double> yaw(-kPi, kPi);
  std::vector<Pose2> out;
  while (static_cast<int>(out.size()) < n) {
    const Vec2 p = g.map_T_grid().transform({ux(rng), uy(rng)});
    const bool want_free = out.size() % 10 < 8;
    if (want_free && g.at_world(p) != Cell::free) continue;
    out.push_back({p.x, p.y, yaw(rng)});
  }
  return out;
}

double distance_to_boundary(const std::vector<Vec2>& poly, Vec2 q) {
  double best = 1e9;
  for (std::size_t i = 0; i < poly.size(); ++i) best = std::min(best, test::point_segment(q, poly[i], poly[(i + 1) % poly.size()]));
  return best;
}

double distance_to_square_boundary(const test::Square& s, Vec2 q) {
  const auto c = s.corners();
  double best = 1e9;
  for (int k = 0; k < 4; ++k) best = std::min(best, test::point_segment(q, c[k], c[(k + 1) % 4]));
  return best;
}

void check_against_brute_force(const std::string& name, std::uint32_t seed, int poses, int depth_every) {
  const OccupancyGrid g = test::load_map(name);
  const Footprint fp;
  ClearanceConfig cfg;
  cfg.query_range_m = 1.0;
  cfg.field_max_distance_m = 2.0;
  FootprintClearance fc;
  fc.configure(g, fp, cfg);
  const double radius = cfg.query_range_m + fp.circumscribed_radius() + 0.2;
  int contacts = 0, separated = 0, beyond = 0;
  const auto all = sample_poses(g, poses, seed);
  for (std::size_t k = 0; k < all.size(); ++k) {
    const Pose2& pose = all[k];
    const bool depth = static_cast<int>(k) % depth_every == 0;
    const test::BruteResult bf = test::brute_clearance(g, fp, pose, radius, depth);
    const ClearanceResult r = fc.clearance(pose);
    SCOPED_TRACE(name + " pose " + std::to_string(pose.x) + " " + std::to_string(pose.y) + " " + std::to_string(pose.yaw));
    ASSERT_EQ(r.in_collision, bf.collision);
    ASSERT_EQ(fc.in_collision(pose), bf.collision);
    ASSERT_EQ(r.in_collision, r.distance <= 0.0);
    if (r.beyond_range) {
      ++beyond;
      ASSERT_GE(bf.signed_distance, cfg.query_range_m - 1e-9);
      // A true lower bound (the brute force itself stops at `radius`).
      if (bf.signed_distance < radius) {
        ASSERT_LE(r.distance, bf.signed_distance + 1e-9);
      }
      continue;
    }
    if (bf.collision) {
      ++contacts;
      if (depth) {
        ASSERT_NEAR(r.distance, bf.signed_distance, 1e-3);
      }
    } else {
      ++separated;
      ASSERT_NEAR(r.distance, bf.signed_distance, 1e-3);
      ASSERT_NEAR(norm(r.obstacle_point - r.robot_point), r.distance, 1e-9);
      ASSERT_NEAR(dot(r.direction, r.obstacle_point - r.robot_point), r.distance, 1e-9);
    }
    // Witnesses on both surfaces: the footprint's boundary and the obstacle cell's square.
    const auto poly = test::placed(fp, g, pose);
    const Vec2 robot_g = g.map_T_grid().inverse_transform(r.robot_point);
    const Vec2 obst_g = g.map_T_grid().inverse_transform(r.obstacle_point);
    const double res = g.resolution();
    const test::Square s{r.cell_col * res, r.cell_row * res, (r.cell_col + 1) * res, (r.cell_row + 1) * res};
    ASSERT_LT(distance_to_boundary(poly, robot_g), 1e-9);
    ASSERT_LT(distance_to_square_boundary(s, obst_g), 1e-9);
    ASSERT_TRUE(fc.is_obstacle(r.cell_col, r.cell_row));
  }
  // The samples exercise every branch.
  EXPECT_GT(contacts, poses / 20) << name;
  EXPECT_GT(separated, poses / 4) << name;
  ::testing::Test::RecordProperty("contacts", contacts);
  ::testing::Test::RecordProperty("separated", separated);
  ::testing::Test::RecordProperty("beyond_range", beyond);
}

// The query visits each row's annulus of cells only (between the field distance and best + R):
// bit for bit the result of visiting every cell of the bounding square in the same order (the
// loop it replaced, written out here), witnesses and the winning cell included.
ClearanceResult full_square_scan(const FootprintClearance& fc, const OccupancyGrid& g, const Footprint& fp, const Pose2& map_T_base,
                                 double range_m) {
  using namespace clearance_detail;
  ClearanceResult out;
  const Pose2& t = g.map_T_grid();
  const Vec2 p = rotate(map_T_base.position() - t.position(), -t.yaw);
  PlacedPolygon poly;
  place(fp, Pose2{p.x, p.y, map_T_base.yaw - t.yaw}, poly);
  const double res = g.resolution();
  const double d0 = fc.field().distance(map_T_base.position());
  const double ub = std::min(d0 + res, range_m);
  const double reach = ub + poly.radius;
  const auto cell = [&](double v) { return static_cast<int>(std::clamp(std::floor(v * (1.0 / res)), -1e8, 1e8)); };
  const int c0 = cell(poly.center.x - reach), c1 = cell(poly.center.x + reach);
  const int r0 = cell(poly.center.y - reach), r1 = cell(poly.center.y + reach);
  double best = ub;
  bool found = false;
  PairResult pr, best_pr;
  for (int r = r0; r <= r1; ++r)
    for (int c = c0; c <= c1; ++c) {
      if (!fc.is_obstacle(c, r)) continue;
      const Box b{c * res, r * res, (c + 1) * res, (r + 1) * res};
      if (box_point_distance(b, poly.center) - poly.radius > best) continue;
      int axis = 0;
      if (sat_separation(poly, b, axis) > best) continue;
      exact_pair(poly, b, pr);
      if (pr.signed_distance <= best && (!found || pr.signed_distance < best)) {
        best = pr.signed_distance, best_pr = pr, found = true;
        out.cell_col = c, out.cell_row = r;
      }
    }
  if (!found) {
    out.beyond_range = true;
    out.distance = std::max(ub, d0 - poly.radius);
    return out;
  }
  out.distance = best;
  out.in_collision = best <= 0.0;
  out.robot_point = t.transform(best_pr.on_polygon);
  out.obstacle_point = t.transform(best_pr.on_box);
  out.direction = t.rotate_vector(best_pr.direction);
  return out;
}

void check_against_full_scan(const std::string& name, std::uint32_t seed) {
  const OccupancyGrid g = test::load_map(name);
  const Footprint fp;
  for (const double range : {0.4, 1.5}) {
    ClearanceConfig cfg;
    cfg.query_range_m = range;
    cfg.field_max_distance_m = 2.0;
    FootprintClearance fc;
    fc.configure(g, fp, cfg);
    int found = 0;
    for (const Pose2& pose : sample_poses(g, 3000, seed)) {
      const ClearanceResult a = fc.clearance(pose), b = full_square_scan(fc, g, fp, pose, range);
      SCOPED_TRACE(name + " pose " + std::to_string(pose.x) + " " + std::to_string(pose.y) + " " + std::to_string(pose.yaw));
      ASSERT_EQ(a.distance, b.distance);
      ASSERT_EQ(a.beyond_range, b.beyond_range);
      ASSERT_EQ(a.in_collision, b.in_collision);
      ASSERT_EQ(a.cell_col, b.cell_col);
      ASSERT_EQ(a.cell_row, b.cell_row);
      ASSERT_EQ(a.robot_point, b.robot_point);
      ASSERT_EQ(a.obstacle_point, b.obstacle_point);
      ASSERT_EQ(a.direction, b.direction);
      found += a.beyond_range ? 0 : 1;
    }
    EXPECT_GT(found, 1000) << name << " " << range;
  }
}

TEST(FootprintClearance, AnnulusScanEqualsFullSquareScanAafCareHome) { check_against_full_scan("aaf_care_home", 31); }
TEST(FootprintClearance, AnnulusScanEqualsFullSquareScanRotatedMitStata) { check_against_full_scan("mit_stata_basement", 32); }

TEST(FootprintClearance, EqualsBruteForceIntelLab) { check_against_brute_force("intel_lab", 21, 1500, 10); }
TEST(FootprintClearance, EqualsBruteForceG4sOffice) { check_against_brute_force("g4s_office", 22, 1500, 10); }
TEST(FootprintClearance, EqualsBruteForceRotatedMitStata) { check_against_brute_force("mit_stata_basement", 23, 1000, 10); }
TEST(FootprintClearance, EqualsBruteForceAafCareHome) { check_against_brute_force("aaf_care_home", 24, 1000, 10); }

TEST(FootprintClearance, InflationGrowsClearanceMonotonically) {
  const OccupancyGrid g = test::load_map("intel_lab");
  FootprintConfig fc_cfg;
  fc_cfg.inflation_m = 0.05;
  FootprintClearance plain, inflated;
  plain.configure(g, Footprint{});
  inflated.configure(g, Footprint{fc_cfg});
  for (const Pose2& p : sample_poses(g, 400, 31)) {
    const ClearanceResult a = plain.clearance(p), b = inflated.clearance(p);
    if (a.beyond_range || a.in_collision) continue;
    // The mitred offset is never less than the margin and at most a few mm more.
    EXPECT_LE(b.distance, a.distance - 0.05 + 1e-9);
    EXPECT_GE(b.distance, a.distance - 0.05 - 0.01);
  }
}

TEST(FootprintClearance, UnconfiguredOrInvalidPoseIsCollision) {
  FootprintClearance fc;
  EXPECT_TRUE(fc.clearance({0, 0, 0}).in_collision);
  EXPECT_TRUE(fc.in_collision({0, 0, 0}));
  fc.configure(test::load_map("intel_lab"), Footprint{});
  EXPECT_TRUE(fc.in_collision({std::nan(""), 1.0, 0.0}));
  EXPECT_TRUE(fc.in_collision({-5.0, -5.0, 0.0}));  // outside the grid is an obstacle
  EXPECT_FALSE(fc.sweep({1, 1, 0}, {0, 0}, DirectionFrame::map, 1.0).hit);
}

// ---- directional query -------------------------------------------------------------------------

bool brute_collision_at(const OccupancyGrid& g, const Footprint& fp, const Pose2& p) {
  return test::brute_clearance(g, fp, p, fp.circumscribed_radius() + 0.1, false).collision;
}

void check_sweep(const std::string& name, std::uint32_t seed) {
  const OccupancyGrid g = test::load_map(name);
  const Footprint fp;
  FootprintClearance fc;
  fc.configure(g, fp);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ang(-kPi, kPi);
  int hits = 0, tested = 0;
  for (const Pose2& pose : sample_poses(g, 600, seed)) {
    if (fc.in_collision(pose)) continue;
    const double a = ang(rng);
    const Vec2 dir_base{std::cos(a), std::sin(a)};
    const double L = 1.0;
    const SweepResult s = fc.sweep(pose, dir_base, DirectionFrame::base, L);
    const Vec2 u = pose.rotate_vector(dir_base);
    ASSERT_NEAR(norm(s.direction - u), 0.0, 1e-12);
    auto at = [&](double t) { return Pose2{pose.x + u.x * t, pose.y + u.y * t, pose.yaw}; };
    // Brute force: 1 cm steps (an obstacle square is 5 cm wide, so no contact interval is
    // skipped), then bisection to 1e-5 m.
    double t_bf = L;
    bool bf_hit = false;
    for (double t = 0.01; t <= L + 1e-12; t += 0.01) {
      if (brute_collision_at(g, fp, at(t))) {
        double lo = t - 0.01, hi = t;
        while (hi - lo > 1e-5) {
          const double mid = 0.5 * (lo + hi);
          (brute_collision_at(g, fp, at(mid)) ? hi : lo) = mid;
        }
        t_bf = hi;
        bf_hit = true;
        break;
      }
    }
    SCOPED_TRACE(name + " pose " + std::to_string(pose.x) + " " + std::to_string(pose.y));
    ++tested;
    if (bf_hit) {
      ++hits;
      ASSERT_TRUE(s.hit);
      ASSERT_NEAR(s.distance, t_bf, 1e-3);
      // Witnesses: the robot point travels onto the obstacle point; the normal opposes motion.
      ASSERT_NEAR(norm(s.robot_point + u * s.distance - s.obstacle_point), 0.0, 1e-9);
      ASSERT_LE(dot(s.normal, u), 1e-9);
      ASSERT_TRUE(fc.is_obstacle(s.cell_col, s.cell_row));
    } else if (s.hit) {
      ASSERT_GE(s.distance, L - 0.011);  // a contact in the last centimetre the steps did not test
    } else {
      ASSERT_DOUBLE_EQ(s.distance, L);
    }
  }
  EXPECT_GT(hits, tested / 10);
  EXPECT_LT(hits, tested);
}

TEST(FootprintClearance, SweepEqualsSmallStepBruteForceIntelLab) { check_sweep("intel_lab", 41); }
TEST(FootprintClearance, SweepEqualsSmallStepBruteForceRotatedMitStata) { check_sweep("mit_stata_basement", 42); }

TEST(FootprintClearance, SweepInContactIsZeroAndMapFrameEqualsBaseFrame) {
  const OccupancyGrid g = test::load_map("g4s_office");
  FootprintClearance fc;
  fc.configure(g, Footprint{});
  int n = 0;
  for (const Pose2& pose : sample_poses(g, 300, 51)) {
    const Vec2 d_base{0.6, -0.8};
    const SweepResult a = fc.sweep(pose, d_base, DirectionFrame::base, 1.5);
    const SweepResult b = fc.sweep(pose, pose.rotate_vector(d_base), DirectionFrame::map, 1.5);
    EXPECT_NEAR(a.distance, b.distance, 1e-12);
    if (fc.in_collision(pose)) {
      EXPECT_EQ(a.distance, 0.0);
      EXPECT_TRUE(a.hit);
      ++n;
    }
  }
  EXPECT_GT(n, 10);
}

}  // namespace
}  // namespace walkmate
