#include "planning/live_overlay.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace walkmate::planning_detail {

void LiveOverlay::build(const LiveObstacles& obstacles, double reach, const Footprint& footprint) {
  empty_ = true;
  lo_ = {1.0, 1.0}, hi_ = {0.0, 0.0};
  const double cell = obstacles.cell_size;
  const int count = std::clamp(obstacles.count, 0, LiveObstacles::kCapacity);
  if (!(cell > 0.0) || !std::isfinite(cell) || !(reach > 0.0) || count == 0) return;
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (int i = 0; i < count; ++i) {
    const Vec2 p = obstacles.points[static_cast<std::size_t>(i)];
    if (!is_finite(p)) continue;
    x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  }
  if (x0 > x1) return;  // no finite point
  reach_ = reach;
  circumscribed_ = footprint.circumscribed_radius();
  lo_ = {x0 - 0.5 * cell, y0 - 0.5 * cell};
  hi_ = {x1 + 0.5 * cell, y1 + 0.5 * cell};
  // Border (an obstacle to the field and the exact query) at least reach + circumscribed + a
  // cell beyond the region [lo - reach, hi + reach] where the overlay is consulted.
  const int pad = static_cast<int>(std::ceil((2.0 * reach + circumscribed_) / cell)) + 2;
  const int w = static_cast<int>(std::lround((hi_.x - lo_.x) / cell)) + 2 * pad;
  const int h = static_cast<int>(std::lround((hi_.y - lo_.y) / cell)) + 2 * pad;
  // Origin on the points' lattice, so each point's square is exactly one overlay cell.
  const Vec2 origin = lo_ - Vec2{pad * cell, pad * cell};
  OccupancyGrid grid(w, h, cell, Pose2{origin.x, origin.y, 0.0}, Cell::free);
  for (int i = 0; i < count; ++i) {
    const Vec2 p = obstacles.points[static_cast<std::size_t>(i)];
    if (!is_finite(p)) continue;
    const int c = static_cast<int>(std::floor((p.x - origin.x) / cell));
    const int r = static_cast<int>(std::floor((p.y - origin.y) / cell));
    if (c >= 0 && r >= 0 && c < w && r < h) grid.set(c, r, Cell::occupied);
  }
  ClearanceConfig cc;
  cc.unknown_is_obstacle = false;
  cc.query_range_m = reach;
  cc.field_max_distance_m = 2.0 * reach;
  // A grid of this snapshot only: sharing its field would push the maps' fields out of the
  // process-wide store (every controller after would rebuild them).
  exact_.configure(grid, footprint, cc, FieldReuse::none);
  empty_ = false;
}

double LiveOverlay::box_distance(Vec2 p) const noexcept {
  const double dx = std::max({lo_.x - p.x, 0.0, p.x - hi_.x}), dy = std::max({lo_.y - p.y, 0.0, p.y - hi_.y});
  return std::sqrt(dx * dx + dy * dy);
}

double LiveOverlay::distance(Vec2 p) const noexcept {
  if (empty_) return std::numeric_limits<double>::infinity();
  const double b = box_distance(p);
  if (b >= reach_) return b;
  return std::max(b, exact_.field().distance(p));  // both are lower bounds
}

double LiveOverlay::footprint_clearance(const Pose2& map_T_base) const noexcept {
  if (empty_) return std::numeric_limits<double>::infinity();
  const double disc = distance(map_T_base.position()) - circumscribed_;
  // Beyond reach the exact query is not needed (and the grid's border could come into range).
  if (box_distance(map_T_base.position()) >= reach_) return disc;
  return std::max(disc, exact_.clearance(map_T_base).distance);
}

}  // namespace walkmate::planning_detail
