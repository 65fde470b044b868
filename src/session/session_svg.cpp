// The therapist's picture of a session: the map (grey), the walked path coloured by R_c,
// takeovers (numbered red rings), stops (blue squares), the closest approach, a 1 m scale bar, a
// legend and the headline numbers on the right. Plain SVG 1.1 so any browser opens it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "session/svg_drawing.hpp"
#include "walkmate/session/session_report.hpp"

namespace walkmate::session {

namespace {

using svg::compliance_colour;
using svg::fmt;
using svg::View;

std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '&':
        o += "&amp;";
        break;
      case '\'':
        o += "&apos;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

// R_c quantised to tenths so a path of tens of thousands of points becomes few polylines.
int compliance_step(double rc) {
  return static_cast<int>(std::lround(std::clamp(rc, 0.0, 1.0) * 10.0));
}

std::string mmss(double s) {
  const long t = std::lround(std::max(0.0, s));
  return t >= 3600 ? fmt("%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60) : fmt("%ld:%02ld", t / 60, t % 60);
}

constexpr double kPlotW = 760, kPlotH = 600, kMargin = 20, kPanelW = 330;

View make_view(const SessionSummary& s, const OccupancyGrid* map) {
  View v;
  bool any = false;
  auto take = [&](Vec2 p) {
    if (!any) {
      v.x0 = v.x1 = p.x;
      v.y0 = v.y1 = p.y;
      any = true;
    }
    v.x0 = std::min(v.x0, p.x), v.x1 = std::max(v.x1, p.x);
    v.y0 = std::min(v.y0, p.y), v.y1 = std::max(v.y1, p.y);
  };
  for (const PathPoint& p : s.path) take(p.position);
  if (!any && map) {
    const double w = map->width() * map->resolution(), h = map->height() * map->resolution();
    for (Vec2 c : {Vec2{0, 0}, Vec2{w, 0}, Vec2{w, h}, Vec2{0, h}}) take(map->map_T_grid().transform(c));
  }
  if (!any) take({0, 0});
  // 2 m around the walk shows the walls and doorways the person passed.
  v.x0 -= 2.0, v.y0 -= 2.0, v.x1 += 2.0, v.y1 += 2.0;
  v.scale = std::min(kPlotW / (v.x1 - v.x0), kPlotH / (v.y1 - v.y0));
  v.ox = kMargin + (kPlotW - (v.x1 - v.x0) * v.scale) / 2.0;
  v.oy = kMargin + (kPlotH - (v.y1 - v.y0) * v.scale) / 2.0;
  return v;
}


void path_layer(std::string& out, const SessionSummary& s, const View& v) {
  if (s.path.size() < 2) return;
  out += "<g fill='none' stroke-width='4' stroke-linecap='round' stroke-linejoin='round'>\n";
  std::size_t i = 1;
  while (i < s.path.size()) {
    // One polyline per run of segments with the same R_c step (a segment takes its end point's
    // R_c: the lowest since the previous point).
    const int step = compliance_step(s.path[i].compliance);
    std::string pts = fmt("%.1f,%.1f", v.px(s.path[i - 1].position.x), v.py(s.path[i - 1].position.y));
    while (i < s.path.size() && compliance_step(s.path[i].compliance) == step) {
      pts += fmt(" %.1f,%.1f", v.px(s.path[i].position.x), v.py(s.path[i].position.y));
      ++i;
    }
    out += "<polyline stroke='" + compliance_colour(step / 10.0) + "' points='" + pts + "'/>\n";
  }
  out += "</g>\n";
  const Vec2 a = s.path.front().position, b = s.path.back().position;
  out +=
      fmt("<circle cx='%.1f' cy='%.1f' r='7' fill='#ffffff' stroke='#000' stroke-width='2'/>\n", v.px(a.x), v.py(a.y));
  // Labels below-left of the ends: takeover numbers sit above-right of their rings.
  out += fmt("<text x='%.1f' y='%.1f' font-size='13' font-weight='bold' text-anchor='end'>start</text>\n",
             v.px(a.x) - 10, v.py(a.y) + 20);
  out += fmt("<circle cx='%.1f' cy='%.1f' r='7' fill='#000'/>\n", v.px(b.x), v.py(b.y));
  out += fmt("<text x='%.1f' y='%.1f' font-size='13' font-weight='bold' text-anchor='end'>end</text>\n", v.px(b.x) - 10,
             v.py(b.y) + 20);
}

void marks_layer(std::string& out, const SessionSummary& s, const View& v) {
  int n = 0;
  std::vector<Vec2> labels;
  for (const TakeoverEpisode& e : s.takeover_episodes) {
    ++n;
    out +=
        fmt("<circle cx='%.1f' cy='%.1f' r='11' fill='none' stroke='#d01010' stroke-width='3'>"
            "<title>takeover %d: %s, %.1f s, min R_c %.2f</title></circle>\n",
            v.px(e.position.x), v.py(e.position.y), n, to_string(e.reason), e.duration_s, e.min_compliance);
    // A number that would sit on an earlier one is left out (the ring and its tooltip stay).
    const Vec2 at{v.px(e.position.x) + 12, v.py(e.position.y) - 10};
    bool crowded = false;
    for (const Vec2& l : labels) crowded = crowded || squared_norm(l - at) < 14.0 * 14.0;
    if (crowded) continue;
    labels.push_back(at);
    out += fmt("<text x='%.1f' y='%.1f' font-size='12' fill='#d01010' font-weight='bold'>%d</text>\n", at.x, at.y, n);
  }
  // Stops on top of the rings: a stop is often where the robot took over.
  for (const StopEpisode& e : s.stop_episodes) {
    out +=
        fmt("<rect x='%.1f' y='%.1f' width='12' height='12' fill='#2060d0' stroke='#fff' stroke-width='1.5'>"
            "<title>stop %.0f s at %.0f s</title></rect>\n",
            v.px(e.position.x) - 6, v.py(e.position.y) - 6, e.duration_s, e.start_s);
  }
  if (s.clearance_known) {
    const double x = v.px(s.min_clearance_position.x), y = v.py(s.min_clearance_position.y);
    out += fmt("<path d='M %.1f %.1f l 14 14 m 0 -14 l -14 14' stroke='#a000a0' stroke-width='3'/>\n", x - 7, y - 7);
  }
  // Scale bar: 1 m in the plot's lower-left corner.
  const double bx = kMargin + 10, by = kMargin + kPlotH - 12;
  out += fmt("<path d='M %.1f %.1f h %.1f' stroke='#000' stroke-width='3'/>\n", bx, by, v.scale);
  out += fmt("<text x='%.1f' y='%.1f' font-size='12'>1 m</text>\n", bx, by - 6);
}

void panel(std::string& out, const SessionSummary& s, const std::string& title) {
  const double x = kMargin + kPlotW + 20;
  double y = kMargin + 18;
  auto line = [&](const std::string& text, int size = 14, const char* weight = "normal") {
    out += fmt("<text x='%.0f' y='%.0f' font-size='%d' font-weight='%s'>", x, y, size, weight) + xml_escape(text) +
           "</text>\n";
    y += size + 8;
  };
  // A long title is split before its "(controller)" part, or shrunk, to stay in the panel.
  const std::size_t paren = title.rfind(" (");
  if (title.size() > 30 && paren != std::string::npos && paren > 0) {
    line(title.substr(0, paren), paren > 30 ? 13 : 17, "bold");
    line(title.substr(paren + 1), 15, "bold");
  } else {
    line(title, title.size() > 30 ? 13 : 17, "bold");
  }
  y += 4;
  line("Session " + mmss(s.session_time_s) + ", walking " + mmss(s.walking_time_s));
  line(fmt("Distance walked %.1f m", s.distance_m));
  line(fmt("Speed %.2f m/s mean, %.2f max", s.mean_walking_speed_mps, s.max_speed_mps));
  line(fmt("Stops %d (%.0f s, longest %.0f s)", s.stops, s.stopped_time_s, s.longest_stop_s));
  line(fmt("Pushes %d (%.0f s pushing)", s.pushes, s.pushing_time_s));
  if (s.pushes > 0) {
    line(fmt("Push force %.1f +/- %.1f N (max %.1f)", s.mean_push_force_n, s.push_force_std_n, s.max_push_force_n));
  } else {
    line("Push force: no pushes (follow mode?)");
  }
  line(fmt("Takeovers %d (%.1f s), mean R_c %.2f", s.takeovers, s.takeover_time_s, s.mean_compliance));
  if (s.safety_stops.empty()) {
    line("Safety stops: none");
  } else {
    for (const StatusTime& st : s.safety_stops)
      line(fmt("Safety stop %s %dx (%.1f s)", st.name.c_str(), st.episodes, st.seconds));
  }
  if (s.knee_temperature_known) {
    line(fmt("Knee max %.1f C, thermal stops %d", s.max_knee_temperature_c, s.thermal_stops));
  } else {
    line(fmt("Thermal stops %d", s.thermal_stops));
  }
  if (s.clearance_known)
    line(fmt("Closest approach %.2f m at %s", s.min_clearance_m, mmss(s.min_clearance_t_s).c_str()));

  // Legend.
  y += 12;
  line("Legend", 15, "bold");
  for (int k = 0; k <= 10; ++k)
    out += fmt("<rect x='%.0f' y='%.0f' width='22' height='12' fill='%s'/>\n", x + 22.0 * k, y - 12,
               compliance_colour(k / 10.0).c_str());
  y += 6;
  out += fmt("<text x='%.0f' y='%.0f' font-size='12'>R_c 0 (robot steers)</text>\n", x, y + 8);
  out += fmt("<text x='%.0f' y='%.0f' font-size='12' text-anchor='end'>1 (person)</text>\n", x + 242, y + 8);
  y += 32;
  out += fmt("<circle cx='%.0f' cy='%.0f' r='8' fill='none' stroke='#d01010' stroke-width='3'/>\n", x + 8, y - 5);
  out += fmt("<text x='%.0f' y='%.0f' font-size='13'>robot took over (numbered)</text>\n", x + 24, y);
  y += 24;
  out += fmt("<rect x='%.0f' y='%.0f' width='12' height='12' fill='#2060d0'/>\n", x + 2, y - 11);
  out += fmt("<text x='%.0f' y='%.0f' font-size='13'>stop (still after walking)</text>\n", x + 24, y);
  y += 24;
  out += fmt("<path d='M %.0f %.0f l 12 12 m 0 -12 l -12 12' stroke='#a000a0' stroke-width='3'/>\n", x + 2, y - 11);
  out += fmt("<text x='%.0f' y='%.0f' font-size='13'>closest approach to an obstacle</text>\n", x + 24, y);
  y += 24;
  out += fmt("<rect x='%.0f' y='%.0f' width='12' height='12' fill='#7a7a7a'/>\n", x + 2, y - 11);
  out += fmt("<text x='%.0f' y='%.0f' font-size='13'>walls, furniture (map)</text>\n", x + 24, y);
}

}  // namespace

std::string session_svg_text(const SessionSummary& s, const OccupancyGrid* map, const std::string& title) {
  const View v = make_view(s, map);
  const double W = kMargin * 2 + kPlotW + kPanelW, H = kMargin * 2 + kPlotH;
  std::string out;
  out += "<?xml version='1.0' encoding='UTF-8'?>\n";
  out +=
      fmt("<svg xmlns='http://www.w3.org/2000/svg' width='%.0f' height='%.0f' viewBox='0 0 %.0f %.0f' "
          "font-family='DejaVu Sans, Arial, sans-serif'>\n",
          W, H, W, H);
  out += "<title>" + xml_escape(title) + "</title>\n";
  out += fmt("<rect x='0' y='0' width='%.0f' height='%.0f' fill='#ffffff'/>\n", W, H);
  out += fmt("<clipPath id='plot'><rect x='%.0f' y='%.0f' width='%.0f' height='%.0f'/></clipPath>\n", kMargin, kMargin,
             kPlotW, kPlotH);
  out += "<g clip-path='url(#plot)'>\n";
  if (map) svg::map_layer(out, *map, v, svg::MapStyle{});
  path_layer(out, s, v);
  marks_layer(out, s, v);
  out += "</g>\n";
  out += fmt("<rect x='%.0f' y='%.0f' width='%.0f' height='%.0f' fill='none' stroke='#999'/>\n", kMargin, kMargin,
             kPlotW, kPlotH);
  panel(out, s, title);
  out += "</svg>\n";
  return out;
}

}  // namespace walkmate::session
