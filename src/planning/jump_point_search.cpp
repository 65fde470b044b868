// Jump point search over GridSearch's traversable cells (Harabor & Grastien, "Online Graph
// Pruning for Pathfinding on Grid Maps", AAAI 2011), in the variant that forbids corner cutting
// (a diagonal step needs both side cells traversable, as in GridSearch::search()). The pruning
// and forced-neighbour rules are those of that variant as used by PathFinding.js
// (JPFMoveDiagonallyIfNoObstacles). The planner calls it for every grid route: a 30 m route
// through a building cost A* 10-20 ms of heap traffic; jumping along rows, columns and
// diagonals pushes only the cells where the route may turn. The straight scans (a diagonal
// jump makes two per step) read the mask as bits, 64 cells at a time, as in Harabor's
// block-based JPS (Harabor & Grastien, "Improving Jump Point Search", ICAPS 2014); they stop
// at the same cells as the paper's cell-by-cell scans, so the paths are the same.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "planning/bit_lines.hpp"
#include "planning/open_list.hpp"
#include "walkmate/planning/grid_search.hpp"

namespace walkmate {
namespace {

using planning_detail::line_bit;
using planning_detail::line_window;

// No cell: the goal's position on a line it is not on, and a scan that found nothing. Far
// enough below every position (>= -kLinePad) that x - kNoCell never wraps.
constexpr int kNoCell = std::numeric_limits<int>::min() / 2;

// A straight scan along `line` (a row or a column of the traversable bits) from position x
// upwards, 64 cells per step, between its neighbouring lines a and b: the first cell that is
// untraversable, the goal, or has a forced neighbour (a side cell traversable whose predecessor
// along the scan is not). That cell if traversable, else kNoCell. The border lines stop it.
int scan_forward(const std::uint64_t* line, const std::uint64_t* a, const std::uint64_t* b, int x, int goal) {
  for (;; x += 64) {
    const std::uint64_t sa = line_window(a, x), sb = line_window(b, x);
    std::uint64_t stops = ~line_window(line, x) | (sa & ~line_window(a, x - 1)) | (sb & ~line_window(b, x - 1));
    const auto to_goal = static_cast<unsigned>(goal - x);
    if (to_goal < 64u) stops |= std::uint64_t{1} << to_goal;
    if (stops != 0u) {
      x += __builtin_ctzll(stops);
      return line_bit(line, x) ? x : kNoCell;
    }
  }
}

// The same scan from position x downwards (the predecessor of a cell is the one above it).
int scan_backward(const std::uint64_t* line, const std::uint64_t* a, const std::uint64_t* b, int x, int goal) {
  for (;; x -= 64) {
    const int lo = x - 63;  // window bit k is cell lo + k, bit 63 is x
    const std::uint64_t sa = line_window(a, lo), sb = line_window(b, lo);
    std::uint64_t stops = ~line_window(line, lo) | (sa & ~line_window(a, lo + 1)) | (sb & ~line_window(b, lo + 1));
    const auto to_goal = static_cast<unsigned>(goal - lo);
    if (to_goal < 64u) stops |= std::uint64_t{1} << to_goal;
    if (stops != 0u) {
      x = lo + 63 - __builtin_clzll(stops);
      return line_bit(line, x) ? x : kNoCell;
    }
  }
}

}  // namespace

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
  // traversable(c, r), for -1 <= c <= width and -1 <= r <= height (the border lines).
  const auto row = [this](int r) { return row_bits_.data() + static_cast<std::size_t>(r + 1) * row_words_; };
  const auto col = [this](int c) { return col_bits_.data() + static_cast<std::size_t>(c + 1) * col_words_; };
  const auto open = [&](int c, int r) { return line_bit(row(r), c); };
  // The first cell where a straight scan from (c, r) (inclusive) along a row (dc = +-1) or a
  // column (dr = +-1) may turn: the goal or a cell with a forced neighbour; kNoCell when an
  // untraversable cell comes first.
  const auto scan_row = [&](int c, int r, int dc) {
    const int on_line = r == gr ? gc : kNoCell;
    return dc > 0 ? scan_forward(row(r), row(r - 1), row(r + 1), c, on_line)
                  : scan_backward(row(r), row(r - 1), row(r + 1), c, on_line);
  };
  const auto scan_col = [&](int c, int r, int dr) {
    const int on_line = c == gc ? gr : kNoCell;
    return dr > 0 ? scan_forward(col(c), col(c - 1), col(c + 1), r, on_line)
                  : scan_backward(col(c), col(c - 1), col(c + 1), r, on_line);
  };
  // The jump point reached from (c, r) (the first cell after the node) along (dc, dr), if any.
  const auto jump = [&](int c, int r, int dc, int dr, int& jc, int& jr) {
    if (dr == 0 || dc == 0) {
      const int x = dr == 0 ? scan_row(c, r, dc) : scan_col(c, r, dr);
      if (x == kNoCell) return false;
      jc = dr == 0 ? x : c, jr = dr == 0 ? r : x;
      return true;
    }
    for (;; c += dc, r += dr) {
      if (!open(c, r)) return false;
      if (c == gc && r == gr) break;
      if (scan_row(c + dc, r, dc) != kNoCell || scan_col(c, r + dr, dr) != kNoCell) break;
      if (!open(c + dc, r) || !open(c, r + dr)) return false;  // no corner cutting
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
