// Jump point search over GridSearch's traversable cells (Harabor & Grastien, "Online Graph
// Pruning for Pathfinding on Grid Maps", AAAI 2011), in the variant that forbids corner cutting
// (a diagonal step needs both side cells traversable, as in GridSearch::search()). The pruning
// and forced-neighbour rules are those of that variant as used by PathFinding.js
// (JPFMoveDiagonallyIfNoObstacles). The planner calls it for every grid route: a 30 m route
// through a building cost A* 10-20 ms of heap traffic; jumping along rows, columns and
// diagonals pushes only the cells where the route may turn.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "planning/open_list.hpp"
#include "walkmate/planning/grid_search.hpp"

namespace walkmate {

GridPath GridSearch::jump_point_search(Vec2 start, Vec2 goal) const {
  GridPath out;
  int sc = 0, sr = 0, gc = 0, gr = 0;
  if (!connected_cells(start, goal, sc, sr, gc, gr)) return out;

  const double res = grid_.resolution();
  const double diagonal = std::sqrt(2.0);
  const auto octile = [&](int dc, int dr) {
    const double dx = std::abs(dc), dy = std::abs(dr);
    return res * (std::max(dx, dy) + (diagonal - 1.0) * std::min(dx, dy));
  };
  // traversable(c, r), for -1 <= c <= width and -1 <= r <= height (the padded mask's border):
  // every scan stops at the first untraversable cell, and looks one cell aside.
  const std::uint8_t* inner = padded_.data() + (width_ + 2) + 1;
  const std::ptrdiff_t stride = width_ + 2;
  const auto open = [inner, stride](int c, int r) { return inner[r * stride + c] != 0; };

  // Whether a straight scan from (c, r) (inclusive) along (dc, dr) meets the goal or a cell
  // with a forced neighbour. Only asked by the diagonal scan: its position is not needed.
  const auto straight_finds = [&](int c, int r, int dc, int dr) {
    for (;; c += dc, r += dr) {
      if (!open(c, r)) return false;
      if (c == gc && r == gr) return true;
      if (dc != 0) {
        if ((open(c, r - 1) && !open(c - dc, r - 1)) || (open(c, r + 1) && !open(c - dc, r + 1))) return true;
      } else {
        if ((open(c - 1, r) && !open(c - 1, r - dr)) || (open(c + 1, r) && !open(c + 1, r - dr))) return true;
      }
    }
  };
  // The jump point reached from (c, r) (the first cell after the node) along (dc, dr), if any.
  const auto jump = [&](int c, int r, int dc, int dr, int& jc, int& jr) {
    for (;;) {
      if (!open(c, r)) return false;
      if (c == gc && r == gr) break;
      if (dc != 0 && dr != 0) {
        if (straight_finds(c + dc, r, dc, 0) || straight_finds(c, r + dr, 0, dr)) break;
        if (!open(c + dc, r) || !open(c, r + dr)) return false;  // no corner cutting
      } else if (dc != 0) {
        if ((open(c, r - 1) && !open(c - dc, r - 1)) || (open(c, r + 1) && !open(c - dc, r + 1))) break;
      } else {
        if ((open(c - 1, r) && !open(c - 1, r - dr)) || (open(c + 1, r) && !open(c + 1, r - dr))) break;
      }
      c += dc, r += dr;
    }
    jc = c, jr = r;
    return true;
  };

  const std::uint32_t q = begin_query(), closed = q + 1;
  const auto g = [&](std::size_t i) { return stamp_[i] >= q ? g_[i] : std::numeric_limits<double>::infinity(); };
  planning_detail::OpenList<double> frontier(256);
  const std::size_t s = index(sc, sr), t = index(gc, gr);
  g_[s] = 0.0, parent_[s] = -1, stamp_[s] = q;
  frontier.push(octile(gc - sc, gr - sr), s);

  int dirs[8][2];
  std::size_t i = 0;
  while (frontier.pop_open(stamp_, closed, i)) {
    ++out.expanded;
    if (i == t) break;
    const int c = col_of(i), r = row_of(i);
    // Pruned successor directions given the direction of arrival.
    int nd = 0;
    const auto add = [&](int dc, int dr) { dirs[nd][0] = dc, dirs[nd][1] = dr, ++nd; };
    if (parent_[i] < 0) {
      for (int dc = -1; dc <= 1; ++dc)
        for (int dr = -1; dr <= 1; ++dr)
          if ((dc != 0 || dr != 0) && open(c + dc, r + dr) && (dc == 0 || dr == 0 || (open(c + dc, r) && open(c, r + dr))))
            add(dc, dr);
    } else {
      const std::size_t p = static_cast<std::size_t>(parent_[i]);
      const int pc = col_of(p), pr = row_of(p);
      const int dc = (c > pc) - (c < pc), dr = (r > pr) - (r < pr);
      if (dc != 0 && dr != 0) {
        const bool along_r = open(c, r + dr), along_c = open(c + dc, r);
        if (along_r) add(0, dr);
        if (along_c) add(dc, 0);
        if (along_r && along_c) add(dc, dr);
      } else if (dc != 0) {
        const bool next = open(c + dc, r), up = open(c, r + 1), down = open(c, r - 1);
        if (next) {
          add(dc, 0);
          if (up) add(dc, 1);
          if (down) add(dc, -1);
        }
        if (up) add(0, 1);
        if (down) add(0, -1);
      } else {
        const bool next = open(c, r + dr), right = open(c + 1, r), left = open(c - 1, r);
        if (next) {
          add(0, dr);
          if (right) add(1, dr);
          if (left) add(-1, dr);
        }
        if (right) add(1, 0);
        if (left) add(-1, 0);
      }
    }
    for (int k = 0; k < nd; ++k) {
      const int dc = dirs[k][0], dr = dirs[k][1];
      // A diagonal successor direction is only legal when both side cells are open.
      if (dc != 0 && dr != 0 && !(open(c + dc, r) && open(c, r + dr))) continue;
      int jc = 0, jr = 0;
      if (!jump(c + dc, r + dr, dc, dr, jc, jr)) continue;
      const std::size_t j = index(jc, jr);
      if (stamp_[j] == closed) continue;
      const double ng = g_[i] + octile(jc - c, jr - r);
      if (ng + 1e-9 < g(j)) {
        g_[j] = ng, stamp_[j] = q;
        parent_[j] = static_cast<std::int32_t>(i);
        frontier.push(ng + octile(gc - jc, gr - jr), j);
      }
    }
  }
  if (stamp_[t] < q) return out;
  finish(s, t, out);
  return out;
}

}  // namespace walkmate
