#include "walkmate/planning/grid_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace walkmate {
namespace {

constexpr int kDc[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDr[8] = {0, 0, 1, -1, 1, -1, 1, -1};

double path_length(const std::vector<Vec2>& pts) {
  double l = 0.0;
  for (std::size_t i = 1; i < pts.size(); ++i) l += norm(pts[i] - pts[i - 1]);
  return l;
}

}  // namespace

double grid_required_distance(double circumscribed, double margin, double cell_size) noexcept {
  return circumscribed + margin + 0.5 * std::sqrt(2.0) * cell_size;
}

GridSearch::GridSearch(const OccupancyGrid& grid, const DistanceField& field, double required_distance)
    : grid_(grid), width_(grid.width()), height_(grid.height()), required_(required_distance) {
  const std::size_t n = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  mask_.assign(n, 0);
  distance_.assign(n, 0.0f);
  for (int r = 0; r < height_; ++r)
    for (int c = 0; c < width_; ++c) {
      const double d = field.distance(grid.cell_center(c, r));
      distance_[index(c, r)] = static_cast<float>(d);
      if (d >= required_distance) {
        mask_[index(c, r)] = 1;
        ++traversable_count_;
      }
    }
  // Scratch for search(), allocated here so no query pays for touching the whole map.
  g_.assign(n, 0.0), parent_.assign(n, -1), stamp_.assign(n, 0u);
  // Connected components by flood fill, so reachability is one lookup.
  components_.assign(n, -1);
  int next = 0;
  std::vector<std::size_t> stack;
  for (std::size_t start = 0; start < n; ++start) {
    if (mask_[start] == 0 || components_[start] >= 0) continue;
    components_[start] = next;
    stack.push_back(start);
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      const int c = static_cast<int>(i % static_cast<std::size_t>(width_));
      const int r = static_cast<int>(i / static_cast<std::size_t>(width_));
      for (int k = 0; k < 8; ++k) {
        const int cc = c + kDc[k], rr = r + kDr[k];
        if (!traversable(cc, rr)) continue;
        const std::size_t j = index(cc, rr);
        if (components_[j] >= 0) continue;
        components_[j] = next;
        stack.push_back(j);
      }
    }
    ++next;
  }
}

void GridSearch::set_live(const DistanceField* live, Vec2 lo, Vec2 hi) {
  for (auto it = patched_.rbegin(); it != patched_.rend(); ++it) {
    traversable_count_ += static_cast<std::size_t>(it->mask) - static_cast<std::size_t>(mask_[it->index]);
    mask_[it->index] = it->mask, distance_[it->index] = it->distance;
  }
  patched_.clear();
  if (live == nullptr || live->empty() || lo.x > hi.x || lo.y > hi.y || width_ == 0) return;
  // The cells under the box: its corners in grid coordinates bound them (the grid may be rotated).
  double u0 = 1e300, v0 = 1e300, u1 = -1e300, v1 = -1e300;
  for (const Vec2 c : {Vec2{lo.x, lo.y}, Vec2{hi.x, lo.y}, Vec2{lo.x, hi.y}, Vec2{hi.x, hi.y}}) {
    const Vec2 g = grid_.map_T_grid().inverse_transform(c) / grid_.resolution();
    u0 = std::min(u0, g.x), v0 = std::min(v0, g.y), u1 = std::max(u1, g.x), v1 = std::max(v1, g.y);
  }
  const auto clampi = [](double v, int hi_index) { return static_cast<int>(std::clamp(v, 0.0, static_cast<double>(hi_index))); };
  const int c0 = clampi(std::floor(u0), width_ - 1), c1 = clampi(std::floor(u1), width_ - 1);
  const int r0 = clampi(std::floor(v0), height_ - 1), r1 = clampi(std::floor(v1), height_ - 1);
  for (int r = r0; r <= r1; ++r)
    for (int c = c0; c <= c1; ++c) {
      const Vec2 p = grid_.cell_center(c, r);
      if (p.x < lo.x || p.y < lo.y || p.x > hi.x || p.y > hi.y) continue;
      const std::size_t i = index(c, r);
      const double d = live->distance(p);
      if (!(d < static_cast<double>(distance_[i]))) continue;  // the prior is closer: unchanged
      patched_.push_back({i, mask_[i], distance_[i]});
      distance_[i] = static_cast<float>(d);
      if (mask_[i] != 0 && d < required_) {
        mask_[i] = 0;
        --traversable_count_;
      }
    }
}

bool GridSearch::traversable(Vec2 p) const noexcept {
  int c = 0, r = 0;
  return grid_.world_to_cell(p, c, r) && traversable(c, r);
}

int GridSearch::component(Vec2 p) const noexcept {
  int c = 0, r = 0;
  if (!grid_.world_to_cell(p, c, r)) return -1;
  return components_[index(c, r)];
}

bool GridSearch::line_of_sight(Vec2 a, Vec2 b) const noexcept {
  const double step = 0.25 * grid_.resolution();
  const int n = std::max(1, static_cast<int>(std::ceil(norm(b - a) / step)));
  for (int k = 0; k <= n; ++k)
    if (!traversable(a + (b - a) * (static_cast<double>(k) / n))) return false;
  return true;
}

GridPath GridSearch::search(Vec2 start, Vec2 goal, double centre_weight, double centre_distance) const {
  GridPath out;
  int sc = 0, sr = 0, gc = 0, gr = 0;
  if (!grid_.world_to_cell(start, sc, sr) || !grid_.world_to_cell(goal, gc, gr)) return out;
  if (!traversable(sc, sr) || !traversable(gc, gr)) return out;
  if (components_[index(sc, sr)] != components_[index(gc, gr)]) return out;

  const double res = grid_.resolution();
  // Octile distance, inflated by 0.1 %: breaks the many ties between equal-cost cells towards
  // the goal (far fewer expansions in open halls) for paths at most 0.1 % longer.
  const auto octile = [&](int c, int r) {
    const double dx = std::abs(c - gc), dy = std::abs(r - gr);
    return 1.001 * res * (std::max(dx, dy) + (std::sqrt(2.0) - 1.0) * std::min(dx, dy));
  };
  const std::size_t n = mask_.size();
  if (g_.size() != n) {
    g_.assign(n, 0.0), parent_.assign(n, -1), stamp_.assign(n, 0u);
    query_ = 0;
  }
  if (++query_ == 0) {  // stamp wrapped: forget everything once
    std::fill(stamp_.begin(), stamp_.end(), 0u);
    query_ = 1;
  }
  const std::uint32_t q = query_;
  const auto g = [&](std::size_t i) { return stamp_[i] == q ? g_[i] : std::numeric_limits<double>::infinity(); };
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const std::size_t s = index(sc, sr), t = index(gc, gr);
  g_[s] = 0.0, parent_[s] = -1, stamp_[s] = q;
  open.push({octile(sc, sr), s});
  const double step_cost[8] = {res, res, res, res, res * std::sqrt(2.0), res * std::sqrt(2.0),
                               res * std::sqrt(2.0), res * std::sqrt(2.0)};
  while (!open.empty()) {
    const auto [f, i] = open.top();
    open.pop();
    const int c = static_cast<int>(i % static_cast<std::size_t>(width_));
    const int r = static_cast<int>(i / static_cast<std::size_t>(width_));
    if (f > g(i) + octile(c, r) + 1e-9) continue;  // stale entry
    ++out.expanded;
    if (i == t) break;
    for (int k = 0; k < 8; ++k) {
      const int cc = c + kDc[k], rr = r + kDr[k];
      if (!traversable(cc, rr)) continue;
      // No corner cutting: a diagonal step needs both side cells traversable.
      if (k >= 4 && (!traversable(c + kDc[k], r) || !traversable(c, r + kDr[k]))) continue;
      const std::size_t j = index(cc, rr);
      double step = step_cost[k];
      if (centre_weight > 0.0 && centre_distance > 0.0) {
        // The penalty only ever adds cost, so the octile heuristic stays admissible.
        const double d = static_cast<double>(distance_[j]);
        if (d < centre_distance) step *= 1.0 + centre_weight * (1.0 - d / centre_distance);
      }
      const double ng = g_[i] + step;
      if (ng + 1e-9 < g(j)) {
        g_[j] = ng, stamp_[j] = q;
        parent_[j] = static_cast<std::int32_t>(i);
        open.push({ng + octile(cc, rr), j});
      }
    }
  }
  if (stamp_[t] != q) return out;
  for (std::size_t i = t;; i = static_cast<std::size_t>(parent_[i])) {
    out.points.push_back(grid_.cell_center(static_cast<int>(i % static_cast<std::size_t>(width_)),
                                           static_cast<int>(i / static_cast<std::size_t>(width_))));
    if (i == s) break;
  }
  std::reverse(out.points.begin(), out.points.end());
  out.found = true;
  out.length = path_length(out.points);
  // Greedy string pulling: from each kept point advance while the next point is still in sight
  // (forward, so the cost grows with the path, not with its square).
  std::size_t a = 0;
  out.smoothed.push_back(out.points.front());
  while (a + 1 < out.points.size()) {
    std::size_t b = a + 1;
    while (b + 1 < out.points.size() && line_of_sight(out.points[a], out.points[b + 1])) ++b;
    out.smoothed.push_back(out.points[b]);
    a = b;
  }
  out.smoothed_length = path_length(out.smoothed);
  return out;
}

}  // namespace walkmate
