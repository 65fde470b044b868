#include "clearance/fcl_narrow_phase.hpp"

#include <cmath>
#include <vector>

#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/detail/convexity_based_algorithm/gjk_libccd.h>
#include <fcl/narrowphase/detail/gjk_solver_libccd.h>

#include "clearance/fcl_prism.hpp"

namespace walkmate::clearance_detail {

namespace {
using BoxGjk = fcl::detail::GJKInitializer<double, fcl::Boxd>;

// FCL's support function of an fcl::Convex (GJKInitializer<Convex>: supportConvex) with its
// vertex search written out: fcl::Convex::findExtremeVertex allocates a std::vector per call
// (fcl::distance() allocates 8 times for a separated pair, measured). The same linear scan FCL
// runs below 33 vertices (first strict maximum), the same rotations, so the same vertex; above,
// FCL walks the edges to an equally extreme one.
void support_prism(const void* obj, const ccd_vec3_t* direction, ccd_vec3_t* out) {
  const auto* c = static_cast<const fcl::detail::ccd_convex_t<double>*>(obj);
  ccd_vec3_t dir;
  ccdVec3Copy(&dir, direction);
  ccdQuatRotVec(&dir, &c->rot_inv);
  const fcl::Vector3d dir_c{dir.v[0], dir.v[1], dir.v[2]};
  const std::vector<fcl::Vector3d>& vertices = c->convex->getVertices();
  int extreme = 0;
  double extreme_value = dir_c.dot(vertices[0]);
  for (int i = 1; i < static_cast<int>(vertices.size()); ++i) {
    const double value = dir_c.dot(vertices[static_cast<std::size_t>(i)]);
    if (value > extreme_value) {
      extreme = i;
      extreme_value = value;
    }
  }
  const fcl::Vector3d& p = vertices[static_cast<std::size_t>(extreme)];
  out->v[0] = p(0);
  out->v[1] = p(1);
  out->v[2] = p(2);
  ccdQuatRotVec(out, &c->rot);
  ccdVec3Add(out, &c->pos);
}

// The witnesses at a bare touch are (nearly) one point: no direction to report.
constexpr double kMinWitnessGap = 1e-12;

fcl::Transform3d robot_transform(const Pose2& grid_T_base) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear() = Eigen::AngleAxisd(grid_T_base.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  tf.translation() = Eigen::Vector3d(grid_T_base.x, grid_T_base.y, 0.0);
  return tf;
}
}  // namespace

struct FclNarrowPhase::Impl {
  std::shared_ptr<fcl::Convexd> prism;
  fcl::Boxd column;
  double column_centre_z = 0.0;
  // What fcl::distance() hands libccd for a shape pair (GJKSolver_libccd's defaults, which
  // DistanceRequest's default tolerance equals).
  fcl::detail::GJKSolver_libccd<double> solver;
  bool epa_depth = false;

  Impl(const Footprint& fp, double cell, double half_height, bool epa)
      : prism(make_prism(fp)),
        column(cell, cell, 2.0 * half_height),
        column_centre_z(0.5 * (fp.z_min() + fp.z_max())),
        epa_depth(epa) {}

  // FCL's GJKSolver_libccd::shapeSignedDistance (epa) or shapeDistance for this pair, with
  // libccd's objects on the stack instead of the two it news per call and the prism's support
  // without its vector; the same libccd calls follow.
  FclAnswer distance(fcl::detail::ccd_convex_t<double>& robot, const Box& b, PairResult& out) const noexcept {
    fcl::detail::ccd_box_t cell;
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    tf.translation() = Eigen::Vector3d(0.5 * (b.x0 + b.x1), 0.5 * (b.y0 + b.y1), column_centre_z);
    fcl::detail::boxToGJK(column, tf, &cell);
    double d = 0.0;
    fcl::Vector3d p1 = fcl::Vector3d::Zero(), p2 = fcl::Vector3d::Zero();
    const auto box_support = BoxGjk::getSupportFunction();
    if (!epa_depth) {
      // Unsigned: GJK alone, allocation-free; libccd answers -1 in contact (no depth).
      fcl::detail::GJKDistance(&robot, &support_prism, &cell, box_support, solver.max_distance_iterations,
                               solver.distance_tolerance, &d, &p1, &p2);
      if (!std::isfinite(d)) return FclAnswer::none;
      if (d < 0.0) return FclAnswer::contact;
    } else {
      try {
        fcl::detail::GJKSignedDistance(&robot, &support_prism, &cell, box_support, solver.max_distance_iterations,
                                       solver.distance_tolerance, &d, &p1, &p2);
      } catch (...) {
        return FclAnswer::none;  // EPA's FailedAtThisConfiguration (a degenerate polytope)
      }
      // EPA's -1 means it failed, not a depth: a cell's column is never a metre inside the shell.
      if (!std::isfinite(d) || (d == -1.0 && p1 == fcl::Vector3d::Zero() && p2 == fcl::Vector3d::Zero())) return FclAnswer::none;
    }
    const Vec2 on_robot{p1.x(), p1.y()}, on_cell{p2.x(), p2.y()};
    const double gap = norm(on_cell - on_robot);
    if (gap < kMinWitnessGap) return FclAnswer::none;
    out.signed_distance = d;
    out.on_polygon = on_robot;
    out.on_box = on_cell;
    // Separated: from the robot toward the cell. In contact the witnesses differ by EPA's
    // penetration vector (robot minus cell): moving the base against it by the depth clears.
    out.direction = d > 0.0 ? (on_cell - on_robot) / gap : (on_robot - on_cell) / gap;
    return d > 0.0 ? FclAnswer::separated : FclAnswer::contact;
  }

  void place(const Pose2& grid_T_base, fcl::detail::ccd_convex_t<double>& robot) const noexcept {
    fcl::detail::convexToGJK(*prism, robot_transform(grid_T_base), &robot);
  }
};

FclNarrowPhase::FclNarrowPhase(const Footprint& fp, double cell_size_m, double max_distance_m, bool epa_depth)
    // A cell's horizontal depth is at most the shell's diameter plus the cell, less than the reach.
    : impl_(std::make_unique<Impl>(fp, cell_size_m,
                                   0.5 * (fp.z_max() - fp.z_min()) +
                                       2.0 * (max_distance_m + 2.0 * fp.circumscribed_radius() + cell_size_m),
                                   epa_depth)) {}

FclNarrowPhase::~FclNarrowPhase() = default;

double FclNarrowPhase::cell_size() const noexcept { return impl_->column.side.x(); }
double FclNarrowPhase::column_half_height() const noexcept { return 0.5 * impl_->column.side.z(); }

void FclNarrowPhase::nearest(const PlacedPolygon& poly, const Pose2& grid_T_base, const CellCandidate* candidates, int n,
                             NearestCell& best, NarrowPhaseCounts* counts) const noexcept {
  fcl::detail::ccd_convex_t<double> robot;
  impl_->place(grid_T_base, robot);
  PairResult pr;
  for (int i = 0; i < n; ++i) {
    const CellCandidate& c = candidates[i];
    if (c.lower_bound > best.distance) return;  // sorted: no later cell can be nearer
    if (counts) ++counts->fcl_calls;
    const FclAnswer answer = impl_->distance(robot, c.box, pr);
    if (answer == FclAnswer::none || (answer == FclAnswer::contact && !impl_->epa_depth)) {
      // GJK found the contact; the closed form gives its depth without EPA's allocations.
      if (counts) ++(answer == FclAnswer::none ? counts->fallbacks : counts->analytic_depths);
      exact_pair(poly, c.box, pr);
    }
    if (pr.signed_distance <= best.distance && (!best.found || pr.signed_distance < best.distance)) {
      best.distance = pr.signed_distance;
      best.pair = pr;
      best.col = c.col;
      best.row = c.row;
      best.found = true;
    }
  }
}

FclAnswer FclNarrowPhase::pair(const Pose2& grid_T_base, const Box& b, PairResult& out) const noexcept {
  fcl::detail::ccd_convex_t<double> robot;
  impl_->place(grid_T_base, robot);
  return impl_->distance(robot, b, out);
}

}  // namespace walkmate::clearance_detail
