// The report's plots of one run over time, drawn as one inline SVG of stacked panels that share
// the time axis.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "report_html.hpp"
#include "session/svg_drawing.hpp"

namespace walkmate::bench::report {

using svg::fmt;

namespace {

// The smallest of 1, 2, 2.5, 5 x 10^k at or above v: axis ends a person reads at a glance.
double nice_ceiling(double v) {
  if (!(v > 0.0)) return 1.0;
  const double p = std::pow(10.0, std::floor(std::log10(v)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * p >= v * (1.0 - 1e-9)) return m * p;
  }
  return 10.0 * p;
}

// Indices of the minimum and maximum of each bucket, in time order.
std::vector<std::size_t> envelope(const std::vector<double>& v, std::size_t max_buckets) {
  std::vector<std::size_t> out;
  const std::size_t n = v.size();
  if (n == 0) return out;
  const std::size_t buckets = std::max<std::size_t>(1, std::min(n, max_buckets));
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::size_t lo = b * n / buckets, hi = std::max(lo + 1, (b + 1) * n / buckets);
    std::size_t imin = lo, imax = lo;
    for (std::size_t i = lo; i < hi && i < n; ++i) {
      if (v[i] < v[imin]) imin = i;
      if (v[i] > v[imax]) imax = i;
    }
    out.push_back(std::min(imin, imax));
    if (imin != imax) out.push_back(std::max(imin, imax));
  }
  return out;
}

struct Panel {
  const char* label;
  const std::vector<double>* values;
  double y_max;  ///< 0: from the data
  const char* colour;
};

constexpr double kWidth = 760.0, kLeft = 58.0, kRight = 12.0, kPanelH = 78.0, kGap = 22.0, kTop = 6.0;

}  // namespace

std::string cycle_plots_svg(const CycleSeries& s, const PlotOptions& options) {
  if (s.t_s.empty()) return "<p class='note'>no cycles recorded</p>";
  std::vector<Panel> panels = {{"speed (m/s)", &s.speed_mps, 0.0, "#3060ff"},
                               {"R_c", &s.compliance, 1.0, "#1a9850"},
                               {"push force (N)", &s.push_n, 0.0, "#a040c0"},
                               {"clearance (m)", &s.clearance_m, 0.0, "#d95f02"}};
  if (options.follow) panels.push_back({"person distance (m)", &s.person_distance_m, 0.0, "#666666"});
  const double t0 = s.t_s.front(), t1 = std::max(s.t_s.back(), t0 + 1e-3);
  const double plot_w = kWidth - kLeft - kRight;
  const double axis_y = kTop + static_cast<double>(panels.size()) * (kPanelH + kGap) - kGap + 14.0;
  const double height = axis_y + 30.0;
  auto px = [&](double t) { return kLeft + (t - t0) / (t1 - t0) * plot_w; };
  std::string out = "<svg class='plots' xmlns='http://www.w3.org/2000/svg' viewBox='0 0 " + fmt("%.0f", kWidth) + " " +
                    fmt("%.0f", height) + "' width='" + fmt("%.0f", kWidth) + "' height='" + fmt("%.0f", height) + "'>";
  // Contact episodes across all panels.
  for (std::size_t i = 0; i < s.contact.size(); ++i) {
    if (!s.contact[i] || (i > 0 && s.contact[i - 1])) continue;
    std::size_t j = i;
    while (j + 1 < s.contact.size() && s.contact[j + 1]) ++j;
    const double x = px(s.t_s[i]), w = std::max(1.5, px(s.t_s[j]) - x);
    out += "<rect x='" + fmt("%.1f", x) + "' y='" + fmt("%.0f", kTop) + "' width='" + fmt("%.1f", w) + "' height='" +
           fmt("%.0f", axis_y - kTop) + "' fill='#e00000' fill-opacity='0.18'><title>contact</title></rect>";
  }
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const Panel& panel = panels[p];
    const std::vector<double>& v = *panel.values;
    const double top = kTop + static_cast<double>(p) * (kPanelH + kGap) + 14.0;
    const double data_max = v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
    const bool band = panel.values == &s.person_distance_m && options.band_max_m > options.band_min_m;
    const double y_max = panel.y_max > 0.0 ? panel.y_max : nice_ceiling(band ? std::max(data_max, options.band_max_m) : data_max);
    auto py = [&](double y) { return top + kPanelH - std::clamp(y / y_max, 0.0, 1.0) * kPanelH; };
    out += "<text x='" + fmt("%.0f", kLeft) + "' y='" + fmt("%.0f", top - 4.0) + "' class='pl'>" + panel.label + "</text>";
    out += "<rect x='" + fmt("%.0f", kLeft) + "' y='" + fmt("%.1f", top) + "' width='" + fmt("%.0f", plot_w) +
           "' height='" + fmt("%.0f", kPanelH) + "' fill='#fafafa' stroke='#bbb'/>";
    out += "<line x1='" + fmt("%.0f", kLeft) + "' x2='" + fmt("%.0f", kLeft + plot_w) + "' y1='" + fmt("%.1f", py(y_max / 2)) +
           "' y2='" + fmt("%.1f", py(y_max / 2)) + "' stroke='#e4e4e4'/>";
    out += "<text x='" + fmt("%.0f", kLeft - 4.0) + "' y='" + fmt("%.1f", top + 4.0) + "' class='ay'>" + fmt("%g", y_max) + "</text>";
    out += "<text x='" + fmt("%.0f", kLeft - 4.0) + "' y='" + fmt("%.1f", top + kPanelH + 3.0) + "' class='ay'>0</text>";
    if (band) {
      out += "<rect x='" + fmt("%.0f", kLeft) + "' y='" + fmt("%.1f", py(options.band_max_m)) + "' width='" +
             fmt("%.0f", plot_w) + "' height='" + fmt("%.1f", py(options.band_min_m) - py(options.band_max_m)) +
             "' fill='#1a9850' fill-opacity='0.12'><title>follow band</title></rect>";
    }
    out += "<polyline fill='none' stroke='" + std::string(panel.colour) + "' stroke-width='1.3' points='";
    for (std::size_t i : envelope(v, options.max_buckets)) out += fmt("%.1f,", px(s.t_s[i])) + fmt("%.1f ", py(v[i]));
    out += "'/>";
  }
  // The shared time axis under the last panel.
  const double step = nice_ceiling((t1 - t0) / 8.0);
  for (double t = std::ceil(t0 / step) * step; t <= t1 + 1e-9; t += step) {
    out += "<text x='" + fmt("%.1f", px(t)) + "' y='" + fmt("%.0f", axis_y + 12.0) + "' class='ax'>" + fmt("%g", t) + "</text>";
  }
  out += "<text x='" + fmt("%.0f", kLeft + plot_w) + "' y='" + fmt("%.0f", axis_y + 24.0) + "' class='axl'>time (s)</text>";
  return out + "</svg>";
}

}  // namespace walkmate::bench::report
