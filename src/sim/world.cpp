#include "walkmate/sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace walkmate::sim {

const char* to_string(TruthKind k) noexcept {
  switch (k) {
    case TruthKind::none: return "none";
    case TruthKind::map: return "map";
    case TruthKind::box: return "box";
    case TruthKind::cylinder: return "cylinder";
    case TruthKind::moving: return "moving";
    case TruthKind::person: return "person";
  }
  return "?";
}

Vec2 MovingDisc::position_at(double t) const noexcept {
  if (waypoints.empty()) return {};
  if (t <= waypoints.front().t) return {waypoints.front().x, waypoints.front().y};
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    const TimedWaypoint& a = waypoints[i - 1];
    const TimedWaypoint& b = waypoints[i];
    if (t <= b.t) {
      const double span = b.t - a.t;
      const double s = span > 0.0 ? (t - a.t) / span : 1.0;
      return {a.x + (b.x - a.x) * s, a.y + (b.y - a.y) * s};
    }
  }
  return {waypoints.back().x, waypoints.back().y};
}

World::World(OccupancyGrid grid, const std::vector<ObstacleSpec>& obstacles) : grid_(std::move(grid)) {
  for (const ObstacleSpec& o : obstacles) {
    switch (o.type) {
      case ObstacleSpec::Type::box: {
        const double hx = 0.5 * o.size_x, hy = 0.5 * o.size_y;
        const Polygon local = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
        Polygon m;
        transform_polygon(local, o.pose, m);
        boxes_.push_back(std::move(m));
        break;
      }
      case ObstacleSpec::Type::cylinder:
        cylinders_.push_back({o.pose.position(), o.radius});
        break;
      case ObstacleSpec::Type::moving:
        moving_.push_back({o.radius, o.waypoints});
        break;
    }
  }
  moving_now_.resize(moving_.size());
  set_time(0.0);
}

void World::set_time(double t) noexcept {
  for (std::size_t i = 0; i < moving_.size(); ++i) moving_now_[i] = moving_[i].position_at(t);
}

void World::set_crowd(std::vector<ReplayedTrack> tracks, double radius) {
  crowd_ = std::move(tracks);
  crowd_radius_ = radius;
  crowd_clock_ = 0.0;
  crowd_pos_.resize(crowd_.size());
  crowd_in_.assign(crowd_.size(), 0);
  for (std::size_t i = 0; i < crowd_.size(); ++i) crowd_pos_[i] = crowd_[i].position_at(0.0);
  crowd_now_.clear();
  crowd_now_.reserve(crowd_.size());  // step_crowd() then never allocates
  for (std::size_t i = 0; i < crowd_.size(); ++i) {
    const ReplayedTrack& m = crowd_[i];
    if (m.start_time() <= 0.0 && m.end_time() >= 0.0) {
      crowd_in_[i] = 1;
      crowd_now_.push_back({m.position_at(0.0), crowd_radius_});
    }
  }
}

void World::keep_crowd_off_start(const Polygon& footprint_map, double keep_away) noexcept {
  const double reach = crowd_radius_ + keep_away;
  std::size_t kept = 0;
  for (std::size_t i = 0; i < crowd_.size(); ++i) {
    if (crowd_in_[i] && point_polygon_distance(footprint_map, crowd_pos_[i]) < reach) crowd_in_[i] = 0;
  }
  for (std::size_t i = 0; i < crowd_.size(); ++i) {
    if (crowd_in_[i]) crowd_now_[kept++] = {crowd_pos_[i], crowd_radius_};
  }
  crowd_now_.resize(kept);
}

void World::step_crowd(double dt, const Polygon& footprint_map, double keep_away) noexcept {
  // Each member heads for where its recording is now, a little faster than recorded so it
  // catches up after a detour. A step that would come within reach of the robot slides along
  // the footprint at that distance (the person walks round the robot); a member the robot came
  // closer to than that slides round at the distance it has, never closer and never pushed
  // away (a member the shell overlaps stands).
  const double reach = crowd_radius_ + keep_away;
  crowd_clock_ += dt;
  crowd_now_.clear();
  for (std::size_t i = 0; i < crowd_.size(); ++i) {
    const ReplayedTrack& m = crowd_[i];
    const Vec2 target = m.position_at(crowd_clock_);
    if (!crowd_in_[i]) {
      // Not in the scene yet: the member keeps to its recording, and enters only where it is
      // not within reach of the robot (a recorded person does not appear inside or against the
      // robot's shell: they would have walked round it on the way in). Until then it holds
      // there, unseen.
      if (crowd_clock_ < m.start_time()) {
        crowd_pos_[i] = target;
        continue;
      }
      if (crowd_clock_ > m.end_time() || point_polygon_distance(footprint_map, crowd_pos_[i]) < reach) continue;
      crowd_in_[i] = 1;
    }
    Vec2 step = target - crowd_pos_[i];
    const double max_step = (1.5 * norm(m.velocity_at(crowd_clock_)) + 0.1) * dt;
    if (norm(step) > max_step) step = normalized(step) * max_step;
    const double d_now = point_polygon_distance(footprint_map, crowd_pos_[i]);
    Vec2 next = crowd_pos_[i] + step;
    Vec2 near;
    const double d_next = point_polygon_distance(footprint_map, next, &near);
    const double keep = std::min(reach, d_now);
    if (d_next < keep) {
      if (keep > 1e-6 && d_next > 1e-6) {
        const Vec2 normal = normalized(next - near);
        next = near + normal * keep;  // slide round the robot
        if (norm(next - crowd_pos_[i]) < 0.5 * norm(step)) {
          // Head-on against a flat face the slide stalls: step sideways, round the side of the
          // robot away from its centre (the shorter way round, and it does not flip-flop), and
          // stay at the kept distance.
          const Vec2 side{-normal.y, normal.x};
          Vec2 centre{};
          for (const Vec2& v : footprint_map) centre += v;
          centre = centre / static_cast<double>(std::max<std::size_t>(footprint_map.size(), 1));
          const double sign = dot(side, centre - crowd_pos_[i]) > 0.0 ? -1.0 : 1.0;
          const Vec2 moved = next + side * (sign * norm(step));
          Vec2 near2;
          const double d2 = point_polygon_distance(footprint_map, moved, &near2);
          next = d2 > 1e-6 ? near2 + normalized(moved - near2) * keep : crowd_pos_[i];
        }
      } else {
        next = crowd_pos_[i];
      }
    }
    crowd_pos_[i] = next;
    if (crowd_clock_ >= m.start_time() && crowd_clock_ <= m.end_time()) crowd_now_.push_back({next, crowd_radius_});
  }
}

void World::set_person(std::optional<Vec2> centre, double radius) noexcept {
  if (centre) {
    person_ = Disc{*centre, radius};
  } else {
    person_.reset();
  }
}

bool World::solid_cell(int col, int row) const noexcept {
  return !grid_.contains(col, row) || grid_.at(col, row) != Cell::free;
}

bool World::solid_at(Vec2 p) const noexcept { return grid_.at_world(p) != Cell::free; }

double World::map_distance(const Polygon& shape_map, Vec2 centre, double bound_r, Vec2* nearest) const {
  // Work in the grid frame, where cells are axis-aligned squares [c, c+1] x [r, r+1] * res.
  const double res = grid_.resolution();
  const Pose2& map_T_grid = grid_.map_T_grid();
  Polygon shape(shape_map.size());
  for (std::size_t i = 0; i < shape_map.size(); ++i) shape[i] = map_T_grid.inverse_transform(shape_map[i]);
  const Vec2 c = map_T_grid.inverse_transform(centre);
  const double half_diag = res * std::sqrt(0.5);
  Polygon square(4);
  double best = kMaxQueryDistance;
  Vec2 best_point_grid{};
  // Grow the window until the best distance found lies inside it: any cell beyond the window is
  // farther than its width from the shape. A wider pass skips the cells of the one before: they
  // were pruned against a best that has only shrunk since, or found no better than it.
  const int width = grid_.width(), height = grid_.height();
  const Cell* cells = grid_.cells().data();
  bool scanned = false;
  int pc0 = 0, pc1 = -1, pr0 = 0, pr1 = -1;  // the previous pass's cells
  for (double window = 0.5;; window *= 2.0) {
    window = std::min(window, kMaxQueryDistance);
    const double reach = bound_r + window;
    const int c0 = static_cast<int>(std::floor((c.x - reach) / res));
    const int c1 = static_cast<int>(std::floor((c.x + reach) / res));
    const int r0 = static_cast<int>(std::floor((c.y - reach) / res));
    const int r1 = static_cast<int>(std::floor((c.y + reach) / res));
    const auto visit = [&](int col, int row, double cy) {
      const bool solid = col < 0 || row < 0 || col >= width || row >= height ||
                         cells[static_cast<std::size_t>(row) * static_cast<std::size_t>(width) + static_cast<std::size_t>(col)] != Cell::free;
      if (!solid) return;
      const Vec2 cc{(col + 0.5) * res, cy};
      // Cheap lower bound first: the cell is at least this far from the shape (squared, with a
      // margin far above rounding, so it drops only cells the exact bound drops too).
      const Vec2 dc = cc - c;
      const double lb_reach = best + bound_r + half_diag + 1e-9;
      if (dc.x * dc.x + dc.y * dc.y > lb_reach * lb_reach) return;
      const double lb = norm(dc) - bound_r - half_diag;
      if (lb >= best) return;
      const double lb2 = point_polygon_distance(shape, cc) - half_diag;
      if (lb2 >= best) return;
      const double x0 = col * res, y0 = row * res;
      square[0] = {x0, y0};
      square[1] = {x0 + res, y0};
      square[2] = {x0 + res, y0 + res};
      square[3] = {x0, y0 + res};
      Vec2 on_sq;
      // A cell that far from the shape cannot touch it (the margin is far above rounding): only
      // the disjoint case's pairs below the best remain to be measured.
      const double d = lb2 > 1e-9 ? disjoint_polygon_distance(shape, square, best, &on_sq) : polygon_distance(shape, square, &on_sq);
      if (d < best) {
        best = d;
        best_point_grid = on_sq;
      }
    };
    // visit() for columns ca..cb of a row, in order. visit() passes over free cells, and inside the
    // grid eight free cells in a row are one zero word (Cell::free is 0): skipped at once.
    const auto visit_run = [&](int row, int ca, int cb, double cy) {
      int col = ca;
      if (row >= 0 && row < height) {
        for (; col <= cb && col < 0; ++col) visit(col, row, cy);
        const int last = std::min(cb, width - 1);
        const Cell* line = cells + static_cast<std::size_t>(row) * static_cast<std::size_t>(width);
        while (col <= last) {
          if (col + 8 <= last + 1) {
            std::uint64_t word = 0;
            std::memcpy(&word, line + col, sizeof word);
            if (word == 0) {
              col += 8;
              continue;
            }
          }
          if (line[col] != Cell::free) visit(col, row, cy);
          ++col;
        }
      }
      for (; col <= cb; ++col) visit(col, row, cy);
    };
    static_assert(static_cast<int>(Cell::free) == 0 && sizeof(Cell) == 1, "free cells are zero bytes");
    for (int row = r0; row <= r1; ++row) {
      const double cy = (row + 0.5) * res;
      if (scanned && row >= pr0 && row <= pr1) {
        visit_run(row, c0, pc0 - 1, cy);
        visit_run(row, std::max(pc1 + 1, c0), c1, cy);
      } else {
        visit_run(row, c0, c1, cy);
      }
    }
    scanned = true;
    pc0 = c0, pc1 = c1, pr0 = r0, pr1 = r1;
    if (best <= window || window >= kMaxQueryDistance) break;
  }
  if (nearest) *nearest = map_T_grid.transform(best_point_grid);
  return best;
}

TruthDistance World::distance(const Polygon& shape_map, bool include_person) const {
  Vec2 centre{};
  for (const Vec2& v : shape_map) centre += v;
  centre = centre / static_cast<double>(std::max<std::size_t>(shape_map.size(), 1));
  double bound_r = 0.0;
  for (const Vec2& v : shape_map) bound_r = std::max(bound_r, norm(v - centre));

  TruthDistance out;
  out.distance = kMaxQueryDistance;
  auto consider = [&](double d, Vec2 p, TruthKind k) {
    if (d < out.distance) {
      out.distance = d;
      out.nearest_point = p;
      out.kind = k;
    }
  };
  Vec2 p;
  const double dm = map_distance(shape_map, centre, bound_r, &p);
  consider(dm, p, TruthKind::map);
  for (const Polygon& b : boxes_) {
    const double d = polygon_distance(shape_map, b, &p);
    consider(d, p, TruthKind::box);
  }
  auto disc = [&](Vec2 cc, double r, TruthKind k) {
    Vec2 q;
    const double d = point_polygon_distance(shape_map, cc, &q);
    const Vec2 toward = normalized(q - cc);
    consider(std::max(0.0, d - r), d > 0.0 ? cc + toward * r : cc, k);
  };
  for (const Disc& d : cylinders_) disc(d.centre, d.radius, TruthKind::cylinder);
  for (std::size_t i = 0; i < moving_.size(); ++i) disc(moving_now_[i], moving_[i].radius, TruthKind::moving);
  for (const Disc& d : crowd_now_) disc(d.centre, d.radius, TruthKind::moving);
  if (include_person && person_) disc(person_->centre, person_->radius, TruthKind::person);
  return out;
}

TruthDistance World::distance(Vec2 centre, double radius, bool include_person) const {
  // A disc as a 16-gon circumscribing it would over-state contact; use the inscribed polygon and
  // subtract the small sagitta so the result stays a lower bound within 1 cm.
  constexpr int kSides = 16;
  Polygon poly(kSides);
  for (int i = 0; i < kSides; ++i) {
    const double a = 2.0 * kPi * i / kSides;
    poly[static_cast<std::size_t>(i)] = centre + Vec2{std::cos(a), std::sin(a)} * radius;
  }
  TruthDistance d = distance(poly, include_person);
  d.distance = std::max(0.0, d.distance - radius * (1.0 - std::cos(kPi / kSides)));
  return d;
}

double World::grid_raycast(Vec2 origin, Vec2 dir, double max_range) const noexcept {
  // Amanatides-Woo traversal in the grid frame; leaving the grid counts as a hit (outside is
  // unknown, which is solid).
  const double res = grid_.resolution();
  const Vec2 o = grid_.map_T_grid().inverse_transform(origin);
  const Vec2 d = rotate(dir, -grid_.map_T_grid().yaw);
  int col = static_cast<int>(std::floor(o.x / res));
  int row = static_cast<int>(std::floor(o.y / res));
  if (solid_cell(col, row)) return 0.0;
  const int step_c = d.x > 0 ? 1 : -1;
  const int step_r = d.y > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double t_dc = d.x != 0.0 ? res / std::fabs(d.x) : inf;
  const double t_dr = d.y != 0.0 ? res / std::fabs(d.y) : inf;
  double t_c = d.x != 0.0 ? ((step_c > 0 ? (col + 1) * res : col * res) - o.x) / d.x : inf;
  double t_r = d.y != 0.0 ? ((step_r > 0 ? (row + 1) * res : row * res) - o.y) / d.y : inf;
  for (;;) {
    double t;
    if (t_c < t_r) {
      t = t_c;
      col += step_c;
      t_c += t_dc;
    } else {
      t = t_r;
      row += step_r;
      t_r += t_dr;
    }
    if (t > max_range) return max_range;
    if (solid_cell(col, row)) return t;
  }
}

double World::raycast(Vec2 origin, double yaw, double max_range, bool include_person) const noexcept {
  const Vec2 dir{std::cos(yaw), std::sin(yaw)};
  double best = grid_raycast(origin, dir, max_range);
  for (const Polygon& b : boxes_) {
    const double s = ray_polygon(origin, dir, b, best);
    if (s >= 0.0 && s < best) best = s;
  }
  for (const Disc& c : cylinders_) {
    const double s = ray_circle(origin, dir, c.centre, c.radius, best);
    if (s >= 0.0 && s < best) best = s;
  }
  for (std::size_t i = 0; i < moving_.size(); ++i) {
    const double s = ray_circle(origin, dir, moving_now_[i], moving_[i].radius, best);
    if (s >= 0.0 && s < best) best = s;
  }
  for (const Disc& c : crowd_now_) {
    const double s = ray_circle(origin, dir, c.centre, c.radius, best);
    if (s >= 0.0 && s < best) best = s;
  }
  if (include_person && person_) {
    const double s = ray_circle(origin, dir, person_->centre, person_->radius, best);
    if (s >= 0.0 && s < best) best = s;
  }
  return best;
}

}  // namespace walkmate::sim
