// FCL as the step's narrow phase: FclNarrowPhase gives what fcl::distance() gives for the same
// prism-cell pair, and the FCL clearance agrees with the analytic oracle over many poses on real
// maps with live obstacles (distance, contact, the side the nearest obstacle is on).
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include <fcl/fcl.h>

#include "clearance/cell_queries.hpp"
#include "clearance/fcl_narrow_phase.hpp"
#include "clearance/fcl_prism.hpp"
#include "clearance/map_fixtures.hpp"
#include "walkmate/clearance/footprint_clearance.hpp"
#include "walkmate/clearance/local_clearance_map.hpp"

namespace walkmate {
namespace {

using test::simulate;

using clearance_detail::Box;
using clearance_detail::FclNarrowPhase;
using clearance_detail::PairResult;

constexpr double kCell = 0.05;

// fcl::distance() on the prism at grid_T_base and the cell's column, signed, with witnesses.
fcl::DistanceResultd fcl_distance(const FclNarrowPhase& narrow, const Footprint& fp, const Pose2& g, const Box& b) {
  fcl::Transform3d tf_robot = fcl::Transform3d::Identity();
  tf_robot.linear() = Eigen::AngleAxisd(g.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  tf_robot.translation() = Eigen::Vector3d(g.x, g.y, 0.0);
  fcl::Transform3d tf_cell = fcl::Transform3d::Identity();
  tf_cell.translation() = Eigen::Vector3d(0.5 * (b.x0 + b.x1), 0.5 * (b.y0 + b.y1), 0.5 * (fp.z_min() + fp.z_max()));
  const fcl::CollisionObjectd robot(clearance_detail::make_prism(fp), tf_robot);
  const fcl::CollisionObjectd cell(std::make_shared<fcl::Boxd>(kCell, kCell, 2.0 * narrow.column_half_height()), tf_cell);
  fcl::DistanceRequestd request;
  request.enable_nearest_points = true;
  request.enable_signed_distance = true;
  request.gjk_solver_type = fcl::GST_LIBCCD;
  fcl::DistanceResultd result;
  fcl::distance(&robot, &cell, request, result);
  return result;
}

TEST(FclNarrowPhase, GivesWhatFclDistanceGivesForThePair) {
  const Footprint fp;
  const FclNarrowPhase narrow(fp, kCell, 1.5, true);
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> u(-0.45, 0.45), yaw(-kPi, kPi);
  int separated = 0, contacts = 0;
  for (int k = 0; k < 400; ++k) {
    const Pose2 g{u(rng), u(rng), yaw(rng)};
    const Box b{0.0, 0.0, kCell, kCell};
    PairResult ours;
    const bool answered = narrow.pair(g, b, ours) != clearance_detail::FclAnswer::none;
    const fcl::DistanceResultd theirs = fcl_distance(narrow, fp, g, b);
    SCOPED_TRACE(std::to_string(g.x) + " " + std::to_string(g.y) + " " + std::to_string(g.yaw));
    if (!answered) continue;  // FCL's EPA gave no answer (its -1 or a throw): the analytic pair answers
    // The same libccd calls on the same objects: the same numbers.
    ASSERT_EQ(ours.signed_distance, theirs.min_distance);
    ASSERT_EQ(ours.on_polygon.x, theirs.nearest_points[0].x());
    ASSERT_EQ(ours.on_polygon.y, theirs.nearest_points[0].y());
    ASSERT_EQ(ours.on_box.x, theirs.nearest_points[1].x());
    ASSERT_EQ(ours.on_box.y, theirs.nearest_points[1].y());
    (ours.signed_distance > 0.0 ? separated : contacts) += 1;
  }
  EXPECT_GT(separated, 100);
  EXPECT_GT(contacts, 20);
}

// The pitfall the column's height avoids: against a column no taller than the shell's band,
// libccd's GJK distance stops early at a support point as far as the current distance.
TEST(FclPitfalls, GjkDistanceStopsEarlyAgainstAShortColumn) {
  const Footprint fp;
  const auto prism = clearance_detail::make_prism(fp);
  const auto band_only = std::make_shared<fcl::Boxd>(kCell, kCell, fp.z_max() - fp.z_min());
  std::mt19937 rng(45);
  std::uniform_real_distribution<double> u(-1.5, 1.5), yaw(-kPi, kPi);
  int wrong = 0, pairs = 0;
  double worst = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const Pose2 g{u(rng), u(rng), yaw(rng)};
    const Box b{0.0, 0.0, kCell, kCell};
    clearance_detail::PlacedPolygon poly;
    clearance_detail::place(fp, g, poly);
    PairResult exact;
    clearance_detail::exact_pair(poly, b, exact);
    if (exact.signed_distance <= 0.0) continue;
    fcl::Transform3d tf_robot = fcl::Transform3d::Identity();
    tf_robot.linear() = Eigen::AngleAxisd(g.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    tf_robot.translation() = Eigen::Vector3d(g.x, g.y, 0.0);
    fcl::Transform3d tf_cell = fcl::Transform3d::Identity();
    tf_cell.translation() = Eigen::Vector3d(0.5 * kCell, 0.5 * kCell, 0.5 * (fp.z_min() + fp.z_max()));
    const fcl::CollisionObjectd robot(prism, tf_robot), cell(band_only, tf_cell);
    fcl::DistanceRequestd request(true, true);
    fcl::DistanceResultd result;
    fcl::distance(&robot, &cell, request, result);
    ++pairs;
    const double error = result.min_distance - exact.signed_distance;
    wrong += error > 1e-3 ? 1 : 0;
    worst = std::max(worst, error);
  }
  EXPECT_GT(wrong, pairs / 10);  // measured: 28 % of these pairs, up to 0.14 m too far
  EXPECT_GT(worst, 0.05);
  std::printf("band-only column: %d of %d separated pairs over 1 mm too far (worst %.3g m)\n", wrong, pairs, worst);
}

TEST(FclNarrowPhase, PairAgreesWithTheAnalyticPairSeparatedAndInContact) {
  const Footprint fp;
  const FclNarrowPhase narrow(fp, kCell, 1.5, true), gjk_only(fp, kCell, 1.5, false);
  std::mt19937 rng(43);
  // Out to the query range: libccd's early stop showed only beyond the column's height.
  std::uniform_real_distribution<double> u(-1.2, 1.2), yaw(-kPi, kPi);
  double worst = 0.0;
  int answered = 0, contacts = 0;
  for (int k = 0; k < 4000; ++k) {
    const Pose2 g{u(rng), u(rng), yaw(rng)};
    const Box b{0.0, 0.0, kCell, kCell};
    clearance_detail::PlacedPolygon poly;
    clearance_detail::place(fp, g, poly);
    PairResult exact, ours;
    clearance_detail::exact_pair(poly, b, exact);
    PairResult unsigned_gjk;
    const clearance_detail::FclAnswer gjk = gjk_only.pair(g, b, unsigned_gjk);
    if (narrow.pair(g, b, ours) == clearance_detail::FclAnswer::none) continue;
    ++answered;
    // GJK alone agrees on contact, and when separated gives the same distance as with EPA on.
    ASSERT_EQ(gjk == clearance_detail::FclAnswer::contact, ours.signed_distance <= 0.0);
    if (gjk == clearance_detail::FclAnswer::separated) {
      ASSERT_EQ(unsigned_gjk.signed_distance, ours.signed_distance);
    }
    SCOPED_TRACE(std::to_string(g.x) + " " + std::to_string(g.y) + " " + std::to_string(g.yaw));
    ASSERT_NEAR(ours.signed_distance, exact.signed_distance, 1e-3);
    contacts += ours.signed_distance <= 0.0 ? 1 : 0;
    worst = std::max(worst, std::fabs(ours.signed_distance - exact.signed_distance));
    // The robot's witness is on the shell; moving by -direction * |d| (contact) or along it (separated) is the answer.
    Vec2 nearest;
    EXPECT_LT(clearance_detail::point_distance(poly, ours.on_polygon, nearest), 1e-4);
    EXPECT_GT(dot(ours.direction, exact.direction), std::cos(0.05)) << ours.signed_distance;
  }
  EXPECT_GT(answered, 3900);
  EXPECT_GT(contacts, 100);
  std::printf("FCL pair vs analytic pair: worst |diff| %.3g m over %d pairs (%d in contact)\n", worst, answered, contacts);
}

// The prior plus boxes it does not know (people, chairs: 0.2 to 0.5 m), for the lasers to see.
OccupancyGrid with_live_boxes(const OccupancyGrid& prior, std::mt19937& rng, int boxes) {
  OccupancyGrid world = prior;
  std::uniform_int_distribution<int> uc(0, prior.width() - 1), ur(0, prior.height() - 1), side(4, 10);
  for (int k = 0; k < boxes; ++k) {
    const int c = uc(rng), r = ur(rng), w = side(rng), h = side(rng);
    for (int dr = 0; dr < h; ++dr)
      for (int dc = 0; dc < w; ++dc)
        if (world.contains(c + dc, r + dr)) world.set(c + dc, r + dr, Cell::occupied);
  }
  return world;
}

// The analytic distance of the cell FCL chose: a tie with the analytic nearest when equal.
double analytic_distance_of_cell(const LocalClearanceMap& local, const Footprint& fp, const Pose2& map_T_base, int col, int row) {
  const double res = local.config().resolution_m;
  const Vec2 o = local.window_origin();
  clearance_detail::PlacedPolygon poly;
  clearance_detail::place(fp, Pose2{map_T_base.x - o.x, map_T_base.y - o.y, map_T_base.yaw}, poly);
  PairResult pr;
  clearance_detail::exact_pair(poly, Box{col * res, row * res, (col + 1) * res, (row + 1) * res}, pr);
  return pr.signed_distance;
}

// The acceptance test: over many poses (free ones and probes up to 0.3 m off them, which
// reach into walls) on real maps with live obstacles, the FCL clearance equals the analytic one
// within 1 mm (FCL's GJK / EPA tolerance is 1e-6 m), agrees on contact and range, and its nearest
// obstacle lies on the same side (or is a cell tied with the analytic nearest).
TEST(FclClearance, AgreesWithTheAnalyticOracleOnRealMapsWithLiveObstacles) {
  const Footprint fp;
  const SensorLayout layout = pepper_sensor_layout();
  double worst_sep = 0.0, worst_depth = 0.0;
  int separated = 0, contacts = 0, ties = 0, beyond = 0;
  std::uint32_t seed = 300;
  for (const char* name : {"intel_lab", "willow_garage", "ut_gdc_3ne", "aaf_care_home"}) {
    const OccupancyGrid prior = test::load_map(name);
    std::mt19937 rng(++seed);
    const OccupancyGrid world = with_live_boxes(prior, rng, prior.width() * prior.height() / 2000);
    LocalClearanceConfig cfg_fcl, cfg_exact;
    // Alternate maps between GJK with the closed-form depth (the default) and GJK / EPA.
    cfg_fcl.clearance_solver = seed % 2 == 1 ? ClearanceSolver::fcl : ClearanceSolver::fcl_epa;
    cfg_exact.clearance_solver = ClearanceSolver::analytic;
    LocalClearanceMap fcl_map, exact_map;
    fcl_map.configure(cfg_fcl, fp, layout, &prior);
    exact_map.configure(cfg_exact, fp, layout, &prior);
    const double w = prior.width() * prior.resolution(), h = prior.height() * prior.resolution();
    std::uniform_real_distribution<double> ux(0.0, w), uy(0.0, h), yaw(-kPi, kPi), off(-0.3, 0.3);
    int poses = 0;
    for (int attempt = 0; attempt < 20000 && poses < 60; ++attempt) {
      const Pose2 p{prior.map_T_grid().transform({ux(rng), uy(rng)}).x, prior.map_T_grid().transform({ux(rng), uy(rng)}).y, yaw(rng)};
      if (world.at_world(p.position()) != Cell::free) continue;
      const double t = 0.1 * poses++;
      const SensorFrame f = simulate(world, layout, p, t);
      ASSERT_EQ(fcl_map.update(t, p, f), Status::ok);
      ASSERT_EQ(exact_map.update(t, p, f), Status::ok);
      for (int probe = 0; probe < 8; ++probe) {
        const Pose2 q = probe == 0 ? p : Pose2{p.x + off(rng), p.y + off(rng), yaw(rng)};
        const ClearanceResult a = fcl_map.clearance(q), b = exact_map.clearance(q);
        SCOPED_TRACE(std::string(name) + " " + std::to_string(q.x) + " " + std::to_string(q.y) + " " + std::to_string(q.yaw));
        ASSERT_EQ(a.beyond_range, b.beyond_range);
        if (a.beyond_range) {
          ++beyond;
          ASSERT_EQ(a.distance, b.distance);
          continue;
        }
        ASSERT_NEAR(a.distance, b.distance, 1e-3);
        ASSERT_EQ(a.in_collision, b.in_collision);
        if (a.in_collision) {
          ++contacts;
          worst_depth = std::max(worst_depth, std::fabs(a.distance - b.distance));
        } else {
          ++separated;
          worst_sep = std::max(worst_sep, std::fabs(a.distance - b.distance));
          ASSERT_NEAR(norm(a.obstacle_point - a.robot_point), a.distance, 1e-6);
        }
        // The robot's witness is on the shell.
        ASSERT_LT(fp.distance(q.inverse_transform(a.robot_point)), 1e-6);
        if (dot(a.direction, b.direction) < std::cos(0.05)) {
          // Another cell at the same distance (a wall parallel to a face, two corners alike).
          ASSERT_NEAR(analytic_distance_of_cell(exact_map, fp, q, a.cell_col, a.cell_row), b.distance, 1e-3);
          ++ties;
        }
      }
    }
    EXPECT_GE(poses, 60) << name;
  }
  EXPECT_GT(separated, 1000);
  EXPECT_GT(contacts, 100);
  std::printf("FCL vs analytic: %d separated (worst %.3g m), %d contacts (worst depth diff %.3g m), %d ties, %d beyond range\n",
              separated, worst_sep, contacts, worst_depth, ties, beyond);
}

// Over the prior map's own cells: how many pairs FCL decides per query, and how often it gives
// no answer (the analytic pair then answers for that cell).
TEST(FclClearance, RunsFewFclPairsPerQueryAndRarelyFallsBack) {
  const OccupancyGrid g = test::load_map("intel_lab");
  const Footprint fp;
  FootprintClearance analytic;
  ClearanceConfig cfg;
  cfg.query_range_m = 1.5;
  analytic.configure(g, fp, cfg);
  std::vector<std::uint8_t> mask(g.cells().size());
  for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = test::is_obstacle(g.cells()[i]) ? 1 : 0;
  const clearance_detail::CellMask m{mask.data(), g.width(), g.height(), g.resolution(), g.map_T_grid()};
  const FclNarrowPhase narrow(fp, g.resolution(), cfg.query_range_m + g.resolution(), false);
  std::mt19937 rng(47);
  std::uniform_real_distribution<double> ux(0.5, g.width() * g.resolution() - 0.5), uy(0.5, g.height() * g.resolution() - 0.5);
  std::uniform_real_distribution<double> yaw(-kPi, kPi);
  clearance_detail::NarrowPhaseCounts counts;
  int queries = 0, max_calls = 0;
  while (queries < 2000) {
    const Vec2 p = g.map_T_grid().transform({ux(rng), uy(rng)});
    if (g.at_world(p) != Cell::free) continue;
    const Pose2 q{p.x, p.y, yaw(rng)};
    const int before = counts.fcl_calls;
    const ClearanceResult a = clearance_detail::query_clearance_fcl(m, analytic.field(), fp, narrow, q, cfg.query_range_m, &counts);
    const ClearanceResult b = analytic.clearance(q);
    ASSERT_EQ(a.beyond_range, b.beyond_range);
    if (!a.beyond_range) {
      ASSERT_NEAR(a.distance, b.distance, 1e-3);
    }
    max_calls = std::max(max_calls, counts.fcl_calls - before);
    ++queries;
  }
  const double mean = static_cast<double>(counts.fcl_calls) / queries;
  std::printf("FCL pairs per query: mean %.2f, max %d; fallbacks %d of %d, contact depths from the closed form %d\n",
              mean, max_calls, counts.fallbacks, counts.fcl_calls, counts.analytic_depths);
  EXPECT_LT(mean, 5.0);
  EXPECT_LT(counts.fallbacks, counts.fcl_calls / 100 + 1);
}

}  // namespace
}  // namespace walkmate
