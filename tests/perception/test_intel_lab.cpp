// Real data: the map built from the Intel Research Lab laser log must match the published
// Intel Lab occupancy map (maps/intel_lab.yaml) once the log frame is aligned with it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "walkmate/map/occupancy_grid.hpp"
#include "walkmate/perception/map_from_log.hpp"

namespace walkmate {
namespace {

// Distance transform-free check: is there a cell of kind `want` whose centre lies within
// radius of p? (The grids are small enough for a local scan.)
bool near_cell(const OccupancyGrid& g, Vec2 p, double radius, Cell want) {
  const Vec2 local = g.map_T_grid().inverse_transform(p);
  const double res = g.resolution();
  const int c0 = static_cast<int>(std::floor(local.x / res)), r0 = static_cast<int>(std::floor(local.y / res));
  const int span = static_cast<int>(std::ceil(radius / res)) + 1;
  for (int dr = -span; dr <= span; ++dr) {
    for (int dc = -span; dc <= span; ++dc) {
      const int c = c0 + dc, r = r0 + dr;
      if (!g.contains(c, r) || g.at(c, r) != want) continue;
      if (norm(g.cell_center(c, r) - p) <= radius + 1e-9) return true;
    }
  }
  return false;
}

struct Scores {
  double built_near_published = 0.0;  // precision: built walls near a published wall
  double published_near_built = 0.0;  // recall: observed published walls near a built wall
  std::size_t built = 0, published_observed = 0;
};

// pub_T_log maps the log's frame into the published map's frame.
Scores score(const OccupancyGrid& built, const OccupancyGrid& published, const Pose2& pub_T_log, double tol) {
  Scores s;
  std::size_t hit = 0;
  for (int r = 0; r < built.height(); ++r) {
    for (int c = 0; c < built.width(); ++c) {
      if (built.at(c, r) != Cell::occupied) continue;
      ++s.built;
      if (near_cell(published, pub_T_log.transform(built.cell_center(c, r)), tol, Cell::occupied)) ++hit;
    }
  }
  s.built_near_published = s.built ? static_cast<double>(hit) / static_cast<double>(s.built) : 0.0;
  // A published wall counts as observed when the built map knows its place: the laser saw it
  // (an occupied cell within tol) or saw through it (free there).
  const Pose2 log_T_pub = pub_T_log.inverse();
  std::size_t found = 0;
  for (int r = 0; r < published.height(); ++r) {
    for (int c = 0; c < published.width(); ++c) {
      if (published.at(c, r) != Cell::occupied) continue;
      const Vec2 p = log_T_pub.transform(published.cell_center(c, r));
      const bool occ = near_cell(built, p, tol, Cell::occupied);
      if (!occ && built.at_world(p) != Cell::free) continue;  // never observed
      ++s.published_observed;
      if (occ) ++found;
    }
  }
  s.published_near_built =
      s.published_observed ? static_cast<double>(found) / static_cast<double>(s.published_observed) : 0.0;
  return s;
}

TEST(IntelLabRealData, BuiltMapMatchesPublishedMap) {
  MapFromLogOptions options;
  options.resolution_m = 0.05;
  const MapFromLogResult r = build_map_from_log(WALKMATE_MAPS_DIR "/laser/intel_lab_corrected.log", options);
  EXPECT_EQ(r.scans_read, 910u);
  // The log's stamps go backwards 4 times (SOURCES.md): those scans are refused, and counted.
  EXPECT_EQ(r.rejected[RejectReason::time_backwards], 4u);
  EXPECT_EQ(r.scans_inserted, 906u);

  const OccupancyGrid published = load_map_server(WALKMATE_MAPS_DIR "/intel_lab.yaml");
  // SOURCES.md: the published grid's origin in the log frame is about [-9.72, -23.64] with yaw
  // 0.048 rad, i.e. log_T_grid; the published yaml keeps origin [0, 0, 0], so pub_T_log is
  // its inverse. Refine by a small search in case the quoted figures are rounded.
  const double tol = 0.1;
  Pose2 best_log_T_grid{-9.72, -23.64, 0.048};
  Scores best = score(r.grid, published, best_log_T_grid.inverse(), tol);
  for (int pass = 0; pass < 2; ++pass) {
    const double dxy = pass == 0 ? 0.05 : 0.025, dyaw = pass == 0 ? 0.004 : 0.002;
    const Pose2 centre = best_log_T_grid;
    for (int i = -1; i <= 1; ++i)
      for (int j = -1; j <= 1; ++j)
        for (int k = -1; k <= 1; ++k) {
          if (i == 0 && j == 0 && k == 0) continue;
          const Pose2 cand{centre.x + i * dxy, centre.y + j * dxy, centre.yaw + k * dyaw};
          const Scores s = score(r.grid, published, cand.inverse(), tol);
          if (s.built_near_published + s.published_near_built > best.built_near_published + best.published_near_built) {
            best = s;
            best_log_T_grid = cand;
          }
        }
  }
  std::printf("alignment log_T_grid = [%.3f, %.3f, %.4f]: %zu built wall cells, %.2f %% near a published wall; "
              "%zu observed published wall cells, %.2f %% near a built wall\n",
              best_log_T_grid.x, best_log_T_grid.y, best_log_T_grid.yaw, best.built, 100.0 * best.built_near_published,
              best.published_observed, 100.0 * best.published_near_built);
  EXPECT_GT(best.built, 5000u);
  EXPECT_GE(best.built_near_published, 0.95);
  EXPECT_GE(best.published_near_built, 0.85);
  // The refinement stays near the quoted alignment.
  EXPECT_NEAR(best_log_T_grid.x, -9.72, 0.15);
  EXPECT_NEAR(best_log_T_grid.y, -23.64, 0.15);
  EXPECT_NEAR(best_log_T_grid.yaw, 0.048, 0.012);
}

}  // namespace
}  // namespace walkmate
