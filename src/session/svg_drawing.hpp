#pragma once
// Drawing pieces shared by the session summary's picture (session_svg.cpp) and the benchmark's
// per-run picture (bench/svg.cpp): printf-style formatting, the R_c colour scale, the map-frame
// view and the occupancy map layer. Internal to the library.
#include <string>

#include "walkmate/core/geometry.hpp"
#include "walkmate/map/occupancy_grid.hpp"

namespace walkmate::svg {

/// printf-style, checked at the call sites by the format attribute (at most 511 characters).
std::string fmt(const char* f, ...) __attribute__((format(printf, 1, 2)));

/// R_c from 1 (green) through yellow to 0 (red).
std::string compliance_colour(double rc);

/// A map-frame box drawn at `scale` pixels per metre, its corner (x0, y1) at pixel (ox, oy).
struct View {
  double x0 = 0, y0 = 0, x1 = 1, y1 = 1, scale = 1, ox = 0, oy = 0;
  double px(double x) const { return ox + (x - x0) * scale; }
  double py(double y) const { return oy + (y1 - y) * scale; }  // SVG y grows downward
};

struct MapStyle {
  const char* occupied = "#7a7a7a";
  const char* unknown = "#dcdcdc";
  int decimals = 1;  ///< of the pixel coordinates
};

/// The grid's occupied and unknown cells under the view, merged into runs per grid row and
/// drawn through the grid's transform (a map_server origin may be rotated).
void map_layer(std::string& out, const OccupancyGrid& grid, const View& view, const MapStyle& style);

}  // namespace walkmate::svg
