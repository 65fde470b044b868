#include "reference/fcl_octree_reference.hpp"

#include <cmath>
#include <vector>

#include "clearance/polygon_box.hpp"

namespace walkmate::clearance_detail {

void FclOctreeReference::build(const OccupancyGrid& grid, const Footprint& fp, const OctreeBuildOptions& o) {
  footprint_ = fp;
  map_T_grid_ = grid.map_T_grid();
  const double res = grid.resolution();
  octree_ = std::make_shared<octomap::OcTree>(res);
  const int k0 = static_cast<int>(std::floor((fp.z_min() - o.vertical_pad_m) / res));
  const int k1 = static_cast<int>(std::floor((fp.z_max() + o.vertical_pad_m) / res));
  for (int r = 0; r < grid.height(); ++r) {
    for (int c = 0; c < grid.width(); ++c) {
      const Cell v = grid.at(c, r);
      if (!(v == Cell::occupied || (v == Cell::unknown && o.unknown_is_obstacle))) continue;
      for (int k = k0; k <= k1; ++k) {
        const octomap::point3d p(static_cast<float>((c + 0.5) * res), static_cast<float>((r + 0.5) * res),
                                 static_cast<float>((k + 0.5) * res));
        octree_->updateNode(p, true, o.lazy);
      }
    }
  }
  if (!o.lazy || o.update_inner) octree_->updateInnerOccupancy();
  if (o.prune) octree_->prune();
  fcl_tree_ = std::make_shared<fcl::OcTreed>(octree_);
  prism_ = make_prism(fp);
  tree_object_ = std::make_unique<fcl::CollisionObjectd>(fcl_tree_, fcl::Transform3d::Identity());
}

fcl::CollisionObjectd FclOctreeReference::robot_object(const Pose2& map_T_base) const {
  const Pose2 g = map_T_grid_.inverse() * map_T_base;
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear() = Eigen::AngleAxisd(g.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  tf.translation() = Eigen::Vector3d(g.x, g.y, 0.0);
  return fcl::CollisionObjectd(prism_, tf);
}

ClearanceResult FclOctreeReference::distance(const Pose2& map_T_base) const {
  const fcl::CollisionObjectd robot = robot_object(map_T_base);
  // A fresh result per query: a reused DistanceResult keeps its old min_distance (pitfall).
  fcl::DistanceRequestd request(true, true);
  fcl::DistanceResultd result;
  fcl::distance(&robot, tree_object_.get(), request, result);
  ClearanceResult out;
  out.distance = result.min_distance;
  out.in_collision = result.min_distance <= 0.0;
  if (out.in_collision) {
    fcl::CollisionRequestd creq(1u << 20, true);
    fcl::CollisionResultd cres;
    fcl::collide(&robot, tree_object_.get(), creq, cres);
    double deepest = 0.0;
    for (std::size_t i = 0; i < cres.numContacts(); ++i) {
      const auto& c = cres.getContact(i);
      if (c.penetration_depth > deepest) {
        deepest = c.penetration_depth;
        const Vec2 p{c.pos.x(), c.pos.y()};
        out.robot_point = map_T_grid_.transform(p);
        out.obstacle_point = out.robot_point;
        out.direction = map_T_grid_.rotate_vector(Vec2{c.normal.x(), c.normal.y()});
      }
    }
    out.distance = -deepest;
    return out;
  }
  // FCL may hand the nearest points back swapped: the robot's is the one on the footprint.
  const Pose2 g = map_T_grid_.inverse() * map_T_base;
  PlacedPolygon poly;
  place(footprint_, g, poly);
  Vec2 a{result.nearest_points[0].x(), result.nearest_points[0].y()};
  Vec2 b{result.nearest_points[1].x(), result.nearest_points[1].y()};
  Vec2 na, nb;
  const double da = point_distance(poly, a, na), db = point_distance(poly, b, nb);
  if (!out.in_collision && db < da) std::swap(a, b);
  out.robot_point = map_T_grid_.transform(a);
  out.obstacle_point = map_T_grid_.transform(b);
  out.direction = normalized(out.obstacle_point - out.robot_point);
  return out;
}

bool FclOctreeReference::collide(const Pose2& map_T_base) const {
  const fcl::CollisionObjectd robot = robot_object(map_T_base);
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(&robot, tree_object_.get(), request, result);
  return result.isCollision();
}

}  // namespace walkmate::clearance_detail
