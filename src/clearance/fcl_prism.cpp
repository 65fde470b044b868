#include "clearance/fcl_prism.hpp"

#include <vector>

namespace walkmate::clearance_detail {

std::shared_ptr<fcl::Convexd> make_prism(const Footprint& fp) {
  const auto& v = fp.vertices();
  const int n = static_cast<int>(v.size());
  auto points = std::make_shared<std::vector<fcl::Vector3d>>();
  for (const Vec2 p : v) points->emplace_back(p.x, p.y, fp.z_min());
  for (const Vec2 p : v) points->emplace_back(p.x, p.y, fp.z_max());
  auto faces = std::make_shared<std::vector<int>>();
  // Bottom (seen from below: clockwise in the plane), top (counter-clockwise), then the sides.
  faces->push_back(n);
  for (int i = n - 1; i >= 0; --i) faces->push_back(i);
  faces->push_back(n);
  for (int i = 0; i < n; ++i) faces->push_back(n + i);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    faces->insert(faces->end(), {4, i, j, n + j, n + i});
  }
  return std::make_shared<fcl::Convexd>(points, n + 2, faces, true);
}

}  // namespace walkmate::clearance_detail
