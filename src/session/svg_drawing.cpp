#include "session/svg_drawing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>

namespace walkmate::svg {

std::string fmt(const char* f, ...) {
  char buf[512];
  va_list ap;
  va_start(ap, f);
  std::vsnprintf(buf, sizeof buf, f, ap);
  va_end(ap);
  return buf;
}

std::string compliance_colour(double rc) {
  rc = std::clamp(rc, 0.0, 1.0);
  const int r = static_cast<int>(std::lround(230.0 * std::min(1.0, 2.0 * (1.0 - rc))));
  const int g = static_cast<int>(std::lround(180.0 * std::min(1.0, 2.0 * rc)));
  return fmt("#%02x%02x20", r, g);
}

void map_layer(std::string& out, const OccupancyGrid& grid, const View& v, const MapStyle& style) {
  const double res = grid.resolution();
  int c_lo = grid.width(), c_hi = -1, r_lo = grid.height(), r_hi = -1;
  for (Vec2 c : {Vec2{v.x0, v.y0}, Vec2{v.x1, v.y0}, Vec2{v.x1, v.y1}, Vec2{v.x0, v.y1}}) {
    const Vec2 g = grid.map_T_grid().inverse_transform(c);
    c_lo = std::min(c_lo, static_cast<int>(std::floor(g.x / res)));
    c_hi = std::max(c_hi, static_cast<int>(std::floor(g.x / res)));
    r_lo = std::min(r_lo, static_cast<int>(std::floor(g.y / res)));
    r_hi = std::max(r_hi, static_cast<int>(std::floor(g.y / res)));
  }
  c_lo = std::max(c_lo, 0), r_lo = std::max(r_lo, 0);
  c_hi = std::min(c_hi, grid.width() - 1), r_hi = std::min(r_hi, grid.height() - 1);
  // crispEdges: adjacent runs must not show hairline seams between them.
  out += "<g stroke='none' shape-rendering='crispEdges'>\n";
  const Pose2& T = grid.map_T_grid();
  for (int row = r_lo; row <= r_hi; ++row) {
    int col = c_lo;
    while (col <= c_hi) {
      const Cell c = grid.at(col, row);
      int end = col;
      while (end + 1 <= c_hi && grid.at(end + 1, row) == c) ++end;
      if (c != Cell::free) {
        const Vec2 p[] = {T.transform({col * res, row * res}), T.transform({(end + 1) * res, row * res}),
                          T.transform({(end + 1) * res, (row + 1) * res}), T.transform({col * res, (row + 1) * res})};
        out += fmt("<polygon fill='%s' points='", c == Cell::occupied ? style.occupied : style.unknown);
        for (const Vec2& q : p) out += fmt("%.*f,%.*f ", style.decimals, v.px(q.x), style.decimals, v.py(q.y));
        out += "'/>\n";
      }
      col = end + 1;
    }
  }
  out += "</g>\n";
}

}  // namespace walkmate::svg
