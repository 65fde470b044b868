#include "walkmate/planning/grid_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <list>
#include <memory>
#include <mutex>

#include "planning/bit_lines.hpp"
#include "planning/open_list.hpp"

namespace walkmate {
namespace {

constexpr int kDc[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDr[8] = {0, 0, 1, -1, 1, -1, 1, -1};

double path_length(const std::vector<Vec2>& pts) {
  double l = 0.0;
  for (std::size_t i = 1; i < pts.size(); ++i) l += norm(pts[i] - pts[i - 1]);
  return l;
}

// The classifications made last: a benchmark run's controllers set up the same searches on the
// same map (several per planner, each a pass over every cell). Keyed by the field's content key
// (DistanceField::content_key) and the geometry and required distance, which decide the result.
struct Classification {
  std::vector<std::uint8_t> mask;
  std::vector<float> distance;
  std::vector<int> components;
  std::vector<std::uint64_t> row_bits, col_bits;
  std::size_t traversable_count = 0;
};
class Classifications {
 public:
  static Classifications& instance() {
    static Classifications c;
    return c;
  }
  std::shared_ptr<const Classification> find(const OccupancyGrid& grid, const DistanceField& field, double required) {
    if (field.content_key() == 0) return nullptr;
    const std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = entries_.begin(); it != entries_.end(); ++it) {
      if (!same(*it, grid, field, required)) continue;
      entries_.splice(entries_.begin(), entries_, it);
      return entries_.front().result;
    }
    return nullptr;
  }
  void store(const OccupancyGrid& grid, const DistanceField& field, double required, Classification c) {
    if (field.content_key() == 0) return;
    Entry e{field.content_key(), grid.width(), grid.height(), grid.resolution(), grid.map_T_grid(), required,
            std::make_shared<const Classification>(std::move(c))};
    const std::lock_guard<std::mutex> lock(mutex_);
    entries_.push_front(std::move(e));
    while (entries_.size() > kCapacity) entries_.pop_back();
  }

 private:
  static constexpr std::size_t kCapacity = 8;  // a planner sets up three per map
  struct Entry {
    std::uint64_t field_key;
    int width, height;
    double resolution;
    Pose2 map_T_grid;
    double required;
    std::shared_ptr<const Classification> result;
  };
  static bool same(const Entry& e, const OccupancyGrid& g, const DistanceField& f, double required) {
    const Pose2& t = g.map_T_grid();
    return e.field_key == f.content_key() && e.width == g.width() && e.height == g.height() && e.resolution == g.resolution() &&
           e.map_T_grid.x == t.x && e.map_T_grid.y == t.y && e.map_T_grid.yaw == t.yaw && e.required == required;
  }
  std::mutex mutex_;
  std::list<Entry> entries_;
};

}  // namespace

double grid_required_distance(double circumscribed, double margin, double cell_size) noexcept {
  return circumscribed + margin + 0.5 * std::sqrt(2.0) * cell_size;
}

GridSearch::GridSearch(const OccupancyGrid& grid, const DistanceField& field, double required_distance)
    : grid_(grid), width_(grid.width()), height_(grid.height()), required_(required_distance) {
  const std::size_t n = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  // Scratch for search(), allocated here so no query pays for touching the whole map.
  g_.assign(n, 0.0), parent_.assign(n, -1), stamp_.assign(n, 0u);
  row_words_ = planning_detail::line_words(width_), col_words_ = planning_detail::line_words(height_);
  Classifications& made = Classifications::instance();
  if (const std::shared_ptr<const Classification> c = made.find(grid, field, required_distance)) {
    mask_ = c->mask, distance_ = c->distance, components_ = c->components;
    row_bits_ = c->row_bits, col_bits_ = c->col_bits;
    traversable_count_ = c->traversable_count;
    return;
  }
  classify(field);
  build_lines();
  made.store(grid, field, required_distance,
             Classification{mask_, distance_, components_, row_bits_, col_bits_, traversable_count_});
}

void GridSearch::build_lines() {
  row_bits_.assign(row_words_ * static_cast<std::size_t>(height_ + 2), 0u);
  col_bits_.assign(col_words_ * static_cast<std::size_t>(width_ + 2), 0u);
  for (std::size_t i = 0; i < mask_.size(); ++i)
    if (mask_[i] != 0) set_mask(i, 1);
}

void GridSearch::set_mask(std::size_t i, std::uint8_t v) noexcept {
  mask_[i] = v;
  const int c = col_of(i), r = row_of(i);
  planning_detail::set_line_bit(row_bits_.data() + static_cast<std::size_t>(r + 1) * row_words_, c, v != 0);
  planning_detail::set_line_bit(col_bits_.data() + static_cast<std::size_t>(c + 1) * col_words_, r, v != 0);
}

void GridSearch::classify(const DistanceField& field) {
  const std::size_t n = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  mask_.assign(n, 0);
  distance_.assign(n, 0.0f);
  for (int r = 0; r < height_; ++r)
    for (int c = 0; c < width_; ++c) {
      const double d = field.distance(grid_.cell_center(c, r));
      distance_[index(c, r)] = static_cast<float>(d);
      if (d >= required_) {
        mask_[index(c, r)] = 1;
        ++traversable_count_;
      }
    }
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
      const int c = col_of(i), r = row_of(i);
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
    set_mask(it->index, it->mask), distance_[it->index] = it->distance;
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
        set_mask(i, 0);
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
  // Sampled at a quarter cell in grid coordinates: the two ends are transformed once, the
  // samples are then cell lookups (the same points world_to_cell() would see).
  const double res = grid_.resolution();
  const Vec2 ga = grid_.map_T_grid().inverse_transform(a) / res;
  const Vec2 gb = grid_.map_T_grid().inverse_transform(b) / res;
  const int n = std::max(1, static_cast<int>(std::ceil(norm(b - a) / (0.25 * res))));
  for (int k = 0; k <= n; ++k) {
    const Vec2 g = ga + (gb - ga) * (static_cast<double>(k) / n);
    const double cx = std::floor(g.x), cy = std::floor(g.y);
    if (!(cx >= 0.0 && cy >= 0.0 && cx < width_ && cy < height_)) return false;
    if (mask_[index(static_cast<int>(cx), static_cast<int>(cy))] == 0) return false;
  }
  return true;
}

bool GridSearch::connected_cells(Vec2 start, Vec2 goal, int& sc, int& sr, int& gc, int& gr) const noexcept {
  if (!grid_.world_to_cell(start, sc, sr) || !grid_.world_to_cell(goal, gc, gr)) return false;
  if (!traversable(sc, sr) || !traversable(gc, gr)) return false;
  return components_[index(sc, sr)] == components_[index(gc, gr)];
}

std::uint32_t GridSearch::begin_query() const {
  const std::size_t n = mask_.size();
  if (g_.size() != n) {
    g_.assign(n, 0.0), parent_.assign(n, -1), stamp_.assign(n, 0u);
    query_ = 0;
  }
  if (query_ >= std::numeric_limits<std::uint32_t>::max() - 2u) {  // stamps about to wrap: forget once
    std::fill(stamp_.begin(), stamp_.end(), 0u);
    query_ = 0;
  }
  // Two stamps per query: q = reached (g_ valid), q + 1 = expanded (closed); older stamps are
  // smaller, so no query pays for clearing the map.
  query_ += 2;
  return query_ - 1;
}

GridPath GridSearch::search(Vec2 start, Vec2 goal, double centre_weight, double centre_distance) const {
  GridPath out;
  int sc = 0, sr = 0, gc = 0, gr = 0;
  if (!connected_cells(start, goal, sc, sr, gc, gr)) return out;

  const double res = grid_.resolution();
  // Octile distance, inflated by 0.1 %: breaks the many ties between equal-cost cells towards
  // the goal (far fewer expansions in open halls) for paths at most 0.1 % longer.
  const auto octile = [&](int c, int r) {
    const double dx = std::abs(c - gc), dy = std::abs(r - gr);
    return 1.001 * res * (std::max(dx, dy) + (std::sqrt(2.0) - 1.0) * std::min(dx, dy));
  };
  const std::uint32_t q = begin_query(), closed = q + 1;
  const auto g = [&](std::size_t i) { return stamp_[i] >= q ? g_[i] : std::numeric_limits<double>::infinity(); };
  // A cell is expanded at most once; with the slightly inflated heuristic that may keep a path
  // up to 0.1 % longer. f as float: a tie broken the other way costs nothing measurable.
  planning_detail::OpenList<float> frontier(4096);
  const std::size_t s = index(sc, sr), t = index(gc, gr);
  g_[s] = 0.0, parent_[s] = -1, stamp_[s] = q;
  frontier.push(octile(sc, sr), s);
  const double step_cost[8] = {res, res, res, res, res * std::sqrt(2.0), res * std::sqrt(2.0),
                               res * std::sqrt(2.0), res * std::sqrt(2.0)};
  const std::ptrdiff_t w = width_;
  const std::ptrdiff_t offset[8] = {1, -1, w, -w, w + 1, -w + 1, w - 1, -w - 1};
  const std::uint8_t* mask = mask_.data();
  std::size_t i = 0;
  while (frontier.pop_open(stamp_, closed, i)) {
    ++out.expanded;
    if (i == t) break;
    const int c = col_of(i), r = row_of(i);
    // Away from the border every neighbour index is valid: plain mask lookups.
    const bool interior = c > 0 && r > 0 && c + 1 < width_ && r + 1 < height_;
    const auto open_at = [&](int k) {
      return interior ? mask[static_cast<std::ptrdiff_t>(i) + offset[k]] != 0 : traversable(c + kDc[k], r + kDr[k]);
    };
    bool side[4];
    for (int k = 0; k < 4; ++k) side[k] = open_at(k);
    for (int k = 0; k < 8; ++k) {
      if (k < 4) {
        if (!side[k]) continue;
      } else {
        // No corner cutting: a diagonal step needs both side cells traversable
        // (k = 4..7 are (+c,+r), (+c,-r), (-c,+r), (-c,-r); sides 0/1 = +c/-c, 2/3 = +r/-r).
        if (!side[k < 6 ? 0 : 1] || !side[(k % 2 == 0) ? 2 : 3] || !open_at(k)) continue;
      }
      const std::size_t j = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(i) + offset[k]);
      if (stamp_[j] == closed) continue;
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
        frontier.push(ng + octile(c + kDc[k], r + kDr[k]), j);
      }
    }
  }
  if (stamp_[t] < q) return out;
  finish(s, t, out);
  return out;
}

void GridSearch::finish(std::size_t s, std::size_t t, GridPath& out) const {
  // Parents may be several cells away along a row, column or diagonal (jump point search):
  // each link is walked cell by cell, so `points` is always the 8-connected cell path.
  const auto col = [&](std::size_t i) { return col_of(i); };
  const auto row = [&](std::size_t i) { return row_of(i); };
  for (std::size_t i = t; i != s; i = static_cast<std::size_t>(parent_[i])) {
    const std::size_t p = static_cast<std::size_t>(parent_[i]);
    const int dc = (col(p) > col(i)) - (col(p) < col(i)), dr = (row(p) > row(i)) - (row(p) < row(i));
    for (int c = col(i), r = row(i); c != col(p) || r != row(p); c += dc, r += dr) out.points.push_back(grid_.cell_center(c, r));
  }
  out.points.push_back(grid_.cell_center(col(s), row(s)));
  std::reverse(out.points.begin(), out.points.end());
  out.found = true;
  out.length = path_length(out.points);
  // Greedy string pulling over the path's turn cells (where its direction changes; the straight
  // runs between them add nothing a vertex could cut): from each kept point advance while the
  // next turn is still in sight. A jump point path has a few dozen turns where its cells number
  // thousands, and each sight test costs its length.
  std::vector<Vec2> turns;
  turns.push_back(out.points.front());
  for (std::size_t i = 1; i + 1 < out.points.size(); ++i) {
    const Vec2 d0 = out.points[i] - out.points[i - 1], d1 = out.points[i + 1] - out.points[i];
    if (std::fabs(cross(d0, d1)) > 1e-12 || dot(d0, d1) < 0.0) turns.push_back(out.points[i]);
  }
  if (out.points.size() > 1) turns.push_back(out.points.back());
  std::size_t a = 0;
  out.smoothed.push_back(turns.front());
  while (a + 1 < turns.size()) {
    std::size_t b = a + 1;
    while (b + 1 < turns.size() && line_of_sight(turns[a], turns[b + 1])) ++b;
    out.smoothed.push_back(turns[b]);
    a = b;
  }
  out.smoothed_length = path_length(out.smoothed);
}

}  // namespace walkmate
