#include "walkmate/bench/svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "session/svg_drawing.hpp"

namespace walkmate::bench {

using svg::compliance_colour;
using svg::fmt;

std::string run_svg(const sim::Simulation& simulation, const sim::RunLog& log, const RunMetrics& m,
                    const std::string& title) {
  const Scenario& s = simulation.scenario();
  // The view: everything the run touched, plus a margin.
  double x0 = s.start.x, x1 = s.start.x, y0 = s.start.y, y1 = s.start.y;
  auto grow = [&](Vec2 p) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  };
  for (const Vec2& p : s.route) grow(p);
  for (const Vec2& p : log.person_path) grow(p);
  for (const sim::StepRecord& r : log.steps) grow(r.pose.position());
  const double margin = 2.0;
  x0 -= margin, y0 -= margin, x1 += margin, y1 += margin;
  const double span = std::max(x1 - x0, y1 - y0);
  const double scale = std::clamp(1000.0 / span, 5.0, 60.0);
  const svg::View v{x0, y0, x1, y1, scale};
  const double W = (x1 - x0) * scale, H = (y1 - y0) * scale;

  std::string out;
  out += fmt("<svg xmlns='http://www.w3.org/2000/svg' width='%.0f' height='%.0f' ", W, H + 60.0);
  out += fmt("viewBox='0 0 %.0f %.0f'>\n", W, H + 60.0);
  out += "<rect width='100%' height='100%' fill='#ffffff'/>\n";
  svg::map_layer(out, simulation.world().grid(), v, svg::MapStyle{"#202020", "#b8b8c0", 2});
  // Scenario obstacles (not in the robot's map): orange.
  for (const auto& b : simulation.world().boxes()) {
    out += "<polygon fill='#ff9900' stroke='#aa5500' points='";
    for (const Vec2& q : b) out += fmt("%.2f,%.2f ", v.px(q.x), v.py(q.y));
    out += "'/>\n";
  }
  for (const auto& c : simulation.world().cylinders()) {
    out += fmt("<circle cx='%.2f' cy='%.2f' ", v.px(c.centre.x), v.py(c.centre.y));
    out += fmt("r='%.2f' fill='#ff9900' stroke='#aa5500' stroke-width='%.1f'/>\n", c.radius * scale, 1.0);
  }
  for (const auto& mv : simulation.world().moving()) {
    out += "<polyline fill='none' stroke='#ff9900' stroke-dasharray='6,4' points='";
    for (const TimedWaypoint& w : mv.waypoints) out += fmt("%.2f,%.2f ", v.px(w.x), v.py(w.y));
    out += "'/>\n";
    if (!mv.waypoints.empty()) {
      out += fmt("<circle cx='%.2f' cy='%.2f' ", v.px(mv.waypoints.front().x), v.py(mv.waypoints.front().y));
      out += fmt("r='%.2f' fill='none' stroke='#ff9900' stroke-width='%.1f'/>\n", mv.radius * scale, 2.0);
    }
  }
  // The route (blue dashed) and the person's path (purple).
  out += "<polyline fill='none' stroke='#3060ff' stroke-width='2' stroke-dasharray='8,5' points='";
  out += fmt("%.2f,%.2f ", v.px(s.start.x), v.py(s.start.y));
  for (const Vec2& p : s.route) out += fmt("%.2f,%.2f ", v.px(p.x), v.py(p.y));
  out += "'/>\n";
  if (!s.route.empty()) {
    out += fmt("<circle cx='%.2f' cy='%.2f' ", v.px(s.route.back().x), v.py(s.route.back().y));
    out += fmt("r='%.2f' fill='none' stroke='#3060ff' stroke-width='%.1f'/>\n", s.goal_tolerance * scale, 2.0);
  }
  if (s.mode == ControlMode::follow) {
    out += "<polyline fill='none' stroke='#a040c0' stroke-width='2' points='";
    for (std::size_t i = 0; i < log.steps.size(); i += 10) {
      out += fmt("%.2f,%.2f ", v.px(log.steps[i].person.x), v.py(log.steps[i].person.y));
    }
    out += "'/>\n";
  }
  // The driven path, one segment per 0.2 s, coloured by R_c.
  const std::size_t stride = 10;
  for (std::size_t i = stride; i < log.steps.size(); i += stride) {
    const Pose2& a = log.steps[i - stride].pose;
    const Pose2& b = log.steps[i].pose;
    double rc = 1.0;
    for (std::size_t k = i - stride; k < i; ++k) rc = std::min(rc, log.steps[k].compliance);
    out += fmt("<line x1='%.2f' y1='%.2f' ", v.px(a.x), v.py(a.y));
    out += fmt("x2='%.2f' y2='%.2f' stroke='", v.px(b.x), v.py(b.y));
    out += compliance_colour(rc) + "' stroke-width='4' stroke-linecap='round'/>\n";
  }
  // Contact episodes: a red cross at each start.
  bool prev = false;
  for (const sim::StepRecord& r : log.steps) {
    if (r.contact && !prev) {
      const double cx = v.px(r.pose.x), cy = v.py(r.pose.y);
      out += fmt("<path d='M%.2f %.2f l12 12 m0 -12 l-12 12' ", cx - 6.0, cy - 6.0);
      out += "stroke='#e00000' stroke-width='3'/>\n";
    }
    prev = r.contact;
  }
  // Start pose (an arrow) and the caption.
  out += fmt("<circle cx='%.2f' cy='%.2f' r='5' fill='#3060ff'/>\n", v.px(s.start.x), v.py(s.start.y));
  out += fmt("<text x='8' y='%.0f' font-family='sans-serif' font-size='14'>", H + 20.0);
  out += title + "</text>\n";
  char cap[512];
  std::snprintf(cap, sizeof cap,
                "success %s, collisions %d, min clearance %.2f m, time %.1f s, agreement %.2f, min R_c %.2f "
                "(path: green R_c 1 .. red 0; orange: obstacles not in the map; blue: route)",
                m.success ? "yes" : "no", m.collisions, m.min_clearance_m, m.time_s, m.agreement, m.min_compliance);
  out += fmt("<text x='8' y='%.0f' font-family='sans-serif' font-size='12'>", H + 42.0);
  out += std::string(cap) + "</text>\n</svg>\n";
  return out;
}

void write_run_svg(const std::string& path, const sim::Simulation& sim, const sim::RunLog& log, const RunMetrics& m,
                   const std::string& title) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot open for writing");
  f << run_svg(sim, log, m, title);
}

}  // namespace walkmate::bench
