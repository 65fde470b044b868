#include "walkmate/clearance/distance_field.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <list>
#include <memory>
#include <mutex>
#include <string>

#include "clearance/edt.hpp"
#include "walkmate/core/error.hpp"

namespace walkmate {

namespace {

using clearance_detail::EdtScratchView;
using clearance_detail::kEdtInf;

// Bilinear interpolation of a convex distance over one cell over-estimates by at most this
// fraction of a cell ((2 - sqrt 2) / 4, see the header); 1e-6 m more covers float storage.
constexpr double kMarginCells = 0.14644660940672624;
constexpr double kStorageSlack_m = 1e-6;

struct Buffers {
  std::uint8_t* seed;
  double* sq;
  EdtScratchView scratch;
};

// Recomputes the vertices [wi0, wi1] x [wj0, wj1] of `out` from the obstacles seen inside the
// vertex window [i0, i1] x [j0, j1] (which must contain every obstacle vertex within
// max_distance of the written box). A vertex is a seed when one of its four cells is an
// obstacle or lies outside the grid: the nearest point of an obstacle square to a vertex is
// always one of the square's corners, so vertex-to-vertex distances are exact.
template <class IsObstacle>
void compute_vertices(const IsObstacle& is_obstacle, int width, int height, int i0, int j0, int i1, int j1, int wi0,
                      int wj0, int wi1, int wj1, double resolution, double max_distance_m, const Buffers& b,
                      float* out) noexcept {
  const int w = i1 - i0 + 1, h = j1 - j0 + 1;
  auto cell = [&](int c, int r) { return c < 0 || r < 0 || c >= width || r >= height || is_obstacle(c, r); };
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) {
      const bool s = cell(i - 1, j - 1) || cell(i, j - 1) || cell(i - 1, j) || cell(i, j);
      b.seed[static_cast<std::size_t>(j - j0) * static_cast<std::size_t>(w) + static_cast<std::size_t>(i - i0)] =
          s ? 1 : 0;
    }
  }
  clearance_detail::squared_edt(b.seed, w, h, b.sq, b.scratch);
  const auto stride = static_cast<std::size_t>(width + 1);
  for (int j = wj0; j <= wj1; ++j) {
    for (int i = wi0; i <= wi1; ++i) {
      const double q = b.sq[static_cast<std::size_t>(j - j0) * static_cast<std::size_t>(w) + static_cast<std::size_t>(i - i0)];
      const double d = q >= kEdtInf ? max_distance_m : std::min(std::sqrt(q) * resolution, max_distance_m);
      out[static_cast<std::size_t>(j) * stride + static_cast<std::size_t>(i)] = static_cast<float>(d);
    }
  }
}

struct OwnedBuffers {
  std::vector<std::uint8_t> seed;
  std::vector<double> sq, f, d, z;
  std::vector<int> v;
  Buffers view(int w, int h) {
    const auto n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    seed.assign(n, 0);
    sq.assign(n, 0.0);
    const auto line = static_cast<std::size_t>(w);
    f.assign(line, 0.0);
    d.assign(line, 0.0);
    v.assign(line, 0);
    z.assign(line + 1, 0.0);
    return {seed.data(), sq.data(), {f.data(), d.data(), v.data(), z.data()}};
  }
};

// The fields built last, by grid: every controller of a benchmark run builds the same fields of
// the same map (the planner's and the exact clearance's), each taking up to a second on a big map.
// A field with a smaller saturation distance follows exactly from one with a larger one (both
// saturate the same exact distance, and float rounding is monotone).
class BuiltFields {
 public:
  struct Found {
    std::shared_ptr<const std::vector<float>> distances;
    double max_distance = 0.0;
    std::uint64_t key = 0;
  };
  static BuiltFields& instance() {
    static BuiltFields fields;
    return fields;
  }
  /// A stored field of this grid with at least max_distance, moved to the front; distances null if none.
  Found find(const OccupancyGrid& grid, bool unknown_is_obstacle, double max_distance) {
    const std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = entries_.begin(); it != entries_.end(); ++it) {
      if (it->unknown_is_obstacle != unknown_is_obstacle || it->max_distance < max_distance || !same_grid(*it, grid)) continue;
      entries_.splice(entries_.begin(), entries_, it);
      Entry& e = entries_.front();
      return {e.distances, e.max_distance, key_of(e, max_distance)};
    }
    return {};
  }
  /// Stores a field just built (replacing a smaller one of the same grid); returns its key.
  std::uint64_t store(const OccupancyGrid& grid, bool unknown_is_obstacle, double max_distance, const std::vector<float>& distances) {
    Entry e{grid.cells(), grid.width(), grid.height(), grid.resolution(), grid.map_T_grid(), unknown_is_obstacle, max_distance,
            std::make_shared<const std::vector<float>>(distances), {}};
    const std::lock_guard<std::mutex> lock(mutex_);
    entries_.remove_if([&](const Entry& o) { return o.unknown_is_obstacle == unknown_is_obstacle && same_grid(o, grid); });
    entries_.push_front(std::move(e));
    while (entries_.size() > kCapacity) entries_.pop_back();
    return key_of(entries_.front(), max_distance);
  }

 private:
  static constexpr std::size_t kCapacity = 4;  // maps
  struct Entry {
    std::vector<Cell> cells;
    int width, height;
    double resolution;
    Pose2 map_T_grid;
    bool unknown_is_obstacle;
    double max_distance;
    std::shared_ptr<const std::vector<float>> distances;
    std::vector<std::pair<double, std::uint64_t>> keys;  // per saturation distance read from it
  };
  static bool same_grid(const Entry& e, const OccupancyGrid& g) {
    const Pose2& t = g.map_T_grid();
    return e.width == g.width() && e.height == g.height() && e.resolution == g.resolution() && e.map_T_grid.x == t.x &&
           e.map_T_grid.y == t.y && e.map_T_grid.yaw == t.yaw && e.cells.size() == g.cells().size() &&
           std::memcmp(e.cells.data(), g.cells().data(), e.cells.size() * sizeof(Cell)) == 0;
  }
  std::uint64_t key_of(Entry& e, double max_distance) {
    for (const auto& [d, k] : e.keys)
      if (d == max_distance) return k;
    e.keys.emplace_back(max_distance, ++next_key_);
    return next_key_;
  }
  std::mutex mutex_;
  std::list<Entry> entries_;
  std::uint64_t next_key_ = 0;
};

}  // namespace

void DistanceField::set_geometry(int width, int height, double resolution, const Pose2& map_T_grid,
                                 double max_distance_m) {
  if (width <= 0 || height <= 0) {
    throw InputError("", "distance_field.grid", std::to_string(width) + "x" + std::to_string(height),
                     "the grid is empty");
  }
  if (!(resolution > 0.0) || !std::isfinite(resolution)) {
    throw InputError("", "distance_field.resolution", std::to_string(resolution), "must be finite and > 0");
  }
  if (!(max_distance_m > 0.0) || !std::isfinite(max_distance_m)) {
    throw InputError("", "distance_field.max_distance", std::to_string(max_distance_m), "must be finite and > 0");
  }
  if (!is_finite(map_T_grid)) {
    throw InputError("", "distance_field.map_T_grid", std::to_string(map_T_grid.x), "must be finite");
  }
  width_ = width;
  height_ = height;
  resolution_ = resolution;
  inv_resolution_ = 1.0 / resolution;
  max_distance_m_ = max_distance_m;
  map_T_grid_ = map_T_grid;
  cos_yaw_ = std::cos(map_T_grid.yaw);
  sin_yaw_ = std::sin(map_T_grid.yaw);
  margin_m_ = kMarginCells * resolution + kStorageSlack_m;
}

void DistanceField::build(const OccupancyGrid& grid, bool unknown_is_obstacle, double max_distance_m, FieldReuse reuse) {
  set_geometry(grid.width(), grid.height(), grid.resolution(), grid.map_T_grid(), max_distance_m);
  unknown_is_obstacle_ = unknown_is_obstacle;
  window_seed_.clear();
  content_key_ = 0;
  BuiltFields& built = BuiltFields::instance();
  const bool share = reuse == FieldReuse::shared;
  if (const BuiltFields::Found f = share ? built.find(grid, unknown_is_obstacle, max_distance_m) : BuiltFields::Found{}; f.distances) {
    const float cap = static_cast<float>(max_distance_m_);
    distances_.resize(f.distances->size());
    std::transform(f.distances->begin(), f.distances->end(), distances_.begin(), [&](float v) { return std::min(v, cap); });
    content_key_ = f.key;
    return;
  }
  distances_.assign(static_cast<std::size_t>(width_ + 1) * static_cast<std::size_t>(height_ + 1), 0.0f);
  OwnedBuffers owned;
  const Buffers b = owned.view(width_ + 1, height_ + 1);
  const auto is_obstacle = [&](int c, int r) {
    const Cell v = grid.at(c, r);
    return v == Cell::occupied || (v == Cell::unknown && unknown_is_obstacle);
  };
  compute_vertices(is_obstacle, width_, height_, 0, 0, width_, height_, 0, 0, width_, height_, resolution_,
                   max_distance_m_, b, distances_.data());
  if (share) content_key_ = built.store(grid, unknown_is_obstacle, max_distance_m_, distances_);
}

void DistanceField::update_region(const OccupancyGrid& grid, Vec2 lo, Vec2 hi) {
  if (distances_.empty()) throw InputError("", "distance_field", "", "update_region() before build()");
  content_key_ = 0;  // no longer the built field
  if (grid.width() != width_ || grid.height() != height_ || grid.resolution() != resolution_) {
    throw InputError("", "distance_field.update_region.grid",
                     std::to_string(grid.width()) + "x" + std::to_string(grid.height()),
                     "not the geometry the field was built from");
  }
  if (!is_finite(lo) || !is_finite(hi)) {
    throw InputError("", "distance_field.update_region.box", std::to_string(lo.x), "must be finite");
  }
  // The changed cells in grid coordinates: the box's corners, transformed (the grid may be
  // rotated), bound the changed cells.
  double gx0 = kEdtInf, gy0 = kEdtInf, gx1 = -kEdtInf, gy1 = -kEdtInf;
  for (const Vec2 c : {Vec2{lo.x, lo.y}, Vec2{hi.x, lo.y}, Vec2{lo.x, hi.y}, Vec2{hi.x, hi.y}}) {
    const Vec2 g = map_T_grid_.inverse_transform(c);
    gx0 = std::min(gx0, g.x);
    gy0 = std::min(gy0, g.y);
    gx1 = std::max(gx1, g.x);
    gy1 = std::max(gy1, g.y);
  }
  const auto clampi = [](double v, int a, int b) {
    return static_cast<int>(std::clamp(v, static_cast<double>(a), static_cast<double>(b)));
  };
  // Changed cells c0..c1 touch vertices c0..c1+1. Their influence on the saturated field reaches
  // max_distance (+1 vertex); obstacles that matter there lie within another max_distance.
  const int reach = static_cast<int>(std::ceil(max_distance_m_ * inv_resolution_)) + 1;
  const int c0 = clampi(std::floor(gx0 * inv_resolution_), 0, width_ - 1);
  const int r0 = clampi(std::floor(gy0 * inv_resolution_), 0, height_ - 1);
  const int c1 = clampi(std::floor(gx1 * inv_resolution_), 0, width_ - 1);
  const int r1 = clampi(std::floor(gy1 * inv_resolution_), 0, height_ - 1);
  const int wi0 = std::max(c0 - reach, 0), wj0 = std::max(r0 - reach, 0);
  const int wi1 = std::min(c1 + 1 + reach, width_), wj1 = std::min(r1 + 1 + reach, height_);
  const int i0 = std::max(wi0 - reach, 0), j0 = std::max(wj0 - reach, 0);
  const int i1 = std::min(wi1 + reach, width_), j1 = std::min(wj1 + reach, height_);
  OwnedBuffers owned;
  const Buffers b = owned.view(i1 - i0 + 1, j1 - j0 + 1);
  const auto is_obstacle = [&](int c, int r) {
    const Cell v = grid.at(c, r);
    return v == Cell::occupied || (v == Cell::unknown && unknown_is_obstacle_);
  };
  compute_vertices(is_obstacle, width_, height_, i0, j0, i1, j1, wi0, wj0, wi1, wj1, resolution_, max_distance_m_, b,
                   distances_.data());
}

void DistanceField::configure_window(int width, int height, double resolution, double max_distance_m) {
  set_geometry(width, height, resolution, Pose2{}, max_distance_m);
  distances_.clear();
  content_key_ = 0;
  window_seed_.assign(static_cast<std::size_t>(width + 1) * static_cast<std::size_t>(height + 1), 1);
}

void DistanceField::set_window(const std::uint8_t* cell_obstacle, const Pose2& map_T_grid) noexcept {
  map_T_grid_ = map_T_grid;
  cos_yaw_ = std::cos(map_T_grid.yaw);
  sin_yaw_ = std::sin(map_T_grid.yaw);
  // Vertex seeds row by row: a vertex is a seed when one of its four cells is an obstacle or
  // outside (the same rule as compute_vertices(), without per-vertex bounds checks).
  const auto W = static_cast<std::size_t>(width_), V = W + 1;
  std::uint8_t* seed = window_seed_.data();
  for (int j = 0; j <= height_; ++j) {
    std::uint8_t* out = seed + static_cast<std::size_t>(j) * V;
    if (j == 0 || j == height_) {
      std::fill(out, out + V, std::uint8_t{1});
      continue;
    }
    const std::uint8_t* below = cell_obstacle + static_cast<std::size_t>(j - 1) * W;
    const std::uint8_t* above = below + W;
    out[0] = 1;
    out[W] = 1;
    for (std::size_t i = 1; i < W; ++i) {
      out[i] = static_cast<std::uint8_t>((below[i - 1] | below[i] | above[i - 1] | above[i]) != 0);
    }
  }
}

float DistanceField::window_vertex(int i, int j) const noexcept {
  // The nearest seed by growing square rings: a seed in ring r is at least r away, so the
  // search ends when r reaches the best distance found, or the saturation distance.
  const int w = width_ + 1, h = height_ + 1;
  const std::uint8_t* seed = window_seed_.data();
  const auto at = [&](int x, int y) { return seed[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)] != 0; };
  long best = -1;
  const auto consider = [&](int dx, int dy) {
    const long q = static_cast<long>(dx) * dx + static_cast<long>(dy) * dy;
    if (best < 0 || q < best) best = q;
  };
  for (int r = 0;; ++r) {
    const long r2 = static_cast<long>(r) * r;
    if ((best >= 0 && r2 >= best) || std::sqrt(static_cast<double>(r2)) * resolution_ >= max_distance_m_) break;
    if (i - r < 0 && j - r < 0 && i + r >= w && j + r >= h) break;  // the ring lies outside
    if (r == 0) {
      if (at(i, j)) best = 0;
      continue;
    }
    const int x0 = std::max(i - r, 0), x1 = std::min(i + r, w - 1);
    for (const int y : {j - r, j + r}) {
      if (y < 0 || y >= h) continue;
      for (int x = x0; x <= x1; ++x)
        if (at(x, y)) consider(x - i, y - j);
    }
    const int y0 = std::max(j - r + 1, 0), y1 = std::min(j + r - 1, h - 1);
    for (const int x : {i - r, i + r}) {
      if (x < 0 || x >= w) continue;
      for (int y = y0; y <= y1; ++y)
        if (at(x, y)) consider(x - i, y - j);
    }
  }
  // The EDT's conversion (compute_vertices()), on the same exact squared distance.
  const double q = best < 0 ? kEdtInf : static_cast<double>(best);
  return static_cast<float>(q >= kEdtInf ? max_distance_m_ : std::min(std::sqrt(q) * resolution_, max_distance_m_));
}

float DistanceField::vertex_value(int i, int j) const noexcept {
  if (!window_seed_.empty()) return window_vertex(i, j);
  return distances_[static_cast<std::size_t>(j) * static_cast<std::size_t>(width_ + 1) + static_cast<std::size_t>(i)];
}

double DistanceField::distance(Vec2 p) const noexcept {
  Vec2 unused;
  return distance_and_gradient(p, unused);
}

double DistanceField::distance_and_gradient(Vec2 p, Vec2& gradient) const noexcept {
  gradient = Vec2{};
  if (empty()) return 0.0;
  // Map -> grid frame (precomputed cos/sin: this is the hot path).
  const double dx = p.x - map_T_grid_.x, dy = p.y - map_T_grid_.y;
  const double u = (cos_yaw_ * dx + sin_yaw_ * dy) * inv_resolution_;
  const double v = (-sin_yaw_ * dx + cos_yaw_ * dy) * inv_resolution_;
  if (!(u >= 0.0 && v >= 0.0 && u <= width_ && v <= height_)) return 0.0;  // outside (and NaN)
  const int i = std::min(static_cast<int>(u), width_ - 1);
  const int j = std::min(static_cast<int>(v), height_ - 1);
  const double fu = u - i, fv = v - j;
  double a, b, c, e;
  if (window_seed_.empty()) {
    const auto stride = static_cast<std::size_t>(width_ + 1);
    const float* row = distances_.data() + static_cast<std::size_t>(j) * stride + static_cast<std::size_t>(i);
    a = row[0], b = row[1], c = row[stride], e = row[stride + 1];
  } else {
    a = window_vertex(i, j), b = window_vertex(i + 1, j), c = window_vertex(i, j + 1), e = window_vertex(i + 1, j + 1);
  }
  const double bottom = a + fu * (b - a), top = c + fu * (e - c);
  const double value = bottom + fv * (top - bottom);
  // Gradient of the bilinear interpolant in grid axes, rotated into the map frame.
  const double gu = ((1.0 - fv) * (b - a) + fv * (e - c)) * inv_resolution_;
  const double gv = (top - bottom) * inv_resolution_;
  gradient = Vec2{cos_yaw_ * gu - sin_yaw_ * gv, sin_yaw_ * gu + cos_yaw_ * gv};
  return std::max(value - margin_m_, 0.0);
}

}  // namespace walkmate
