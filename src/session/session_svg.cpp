// The therapist's picture of a session: the map (grey), the walked path coloured by how much the
// robot steered, what the robot sensed close by, what it steered round or stopped for, stops,
// the closest approach, the simulator's truth when given, a 1 m scale bar, and on the right the
// session told in sentences (session_story.cpp) with a legend. Every word comes from the
// language's strings table; plain SVG 1.1 so any browser opens it.
#include <algorithm>
#include <cmath>
#include <vector>

#include "session/session_story.hpp"
#include "session/strings.hpp"
#include "session/svg_drawing.hpp"
#include "walkmate/session/session_report.hpp"

namespace walkmate::session {

namespace {

using svg::compliance_colour;
using svg::fmt;
using svg::View;

// The length of the valid UTF-8 sequence starting at s[i], or 0 when it is not one.
std::size_t utf8_length(const std::string& s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  const std::size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3 : (c >> 3) == 0x1e ? 4 : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((b(i + k) >> 6) != 0x2) return 0;
  }
  return n;
}

// Text for XML: markup characters escaped; bytes that are not UTF-8 and control characters
// (an id typed or read from a file) become U+FFFD, so the picture always opens.
std::string xml_escape(const std::string& s) {
  std::string o;
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = utf8_length(s, i);
    const char c = s[i];
    if (n == 0 || (n == 1 && static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n')) {
      o += "\xef\xbf\xbd";
      i += 1;
      continue;
    }
    if (n > 1) {
      o.append(s, i, n);
      i += n;
      continue;
    }
    ++i;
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

// The person's share (1 - the robot's steering) in tenths, so a path of tens of thousands of
// points becomes few polylines.
int steering_step(const PathPoint& p) {
  return static_cast<int>(std::lround(std::clamp(1.0 - p.robot_steering, 0.0, 1.0) * 10.0));
}

std::string percent(double robot_share) {
  return std::to_string(std::lround(100.0 * std::clamp(robot_share, 0.0, 1.0)));
}

constexpr double kPlotW = 760, kPlotH = 640, kMargin = 20, kPanelW = 500;
constexpr const char* kCause = "#e07000";
constexpr const char* kNear = "#b07840";
constexpr const char* kTruth = "#6a3d9a";
constexpr const char* kFollowed = "#1f78b4";

// The plot is as tall as the walk needs (a corridor walk is a wide, low picture), between these.
constexpr double kPlotMinH = 360;

View make_view(const SessionSummary& s, const OccupancyGrid* map, double& plot_h) {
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
  plot_h = std::clamp(kPlotW * (v.y1 - v.y0) / (v.x1 - v.x0), kPlotMinH, kPlotH);
  v.scale = std::min(kPlotW / (v.x1 - v.x0), plot_h / (v.y1 - v.y0));
  v.ox = kMargin + (kPlotW - (v.x1 - v.x0) * v.scale) / 2.0;
  v.oy = kMargin + (plot_h - (v.y1 - v.y0) * v.scale) / 2.0;
  return v;
}

std::string points(const std::vector<Vec2>& pts, const View& v) {
  std::string o;
  for (const Vec2& p : pts) o += fmt("%.1f,%.1f ", v.px(p.x), v.py(p.y));
  return o;
}

void truth_layer(std::string& out, const SessionTruth* truth, const View& v) {
  if (!truth) return;
  for (const auto& shape : truth->obstacles) {
    out += fmt("<polygon fill='%s' fill-opacity='0.25' stroke='%s' stroke-width='2' stroke-dasharray='5,3' points='",
               kTruth, kTruth) +
           points(shape, v) + "'/>\n";
  }
  for (const auto& path : truth->people_paths) {
    out += fmt("<polyline fill='none' stroke='%s' stroke-width='2' stroke-dasharray='2,4' points='", kTruth) +
           points(path, v) + "'/>\n";
  }
}

void near_layer(std::string& out, const SessionSummary& s, const View& v) {
  if (s.obstacles_near.empty()) return;
  out += fmt("<g fill='%s' fill-opacity='0.6'>\n", kNear);
  for (const Vec2& p : s.obstacles_near) out += fmt("<circle cx='%.1f' cy='%.1f' r='2'/>\n", v.px(p.x), v.py(p.y));
  out += "</g>\n";
}

void followed_layer(std::string& out, const SessionSummary& s, const View& v) {
  std::vector<Vec2> run;
  auto flush = [&] {
    if (run.size() >= 2) {
      out += fmt("<polyline fill='none' stroke='%s' stroke-width='2.5' points='", kFollowed) + points(run, v) +
             "'/>\n";
    }
    run.clear();
  };
  for (const PathPoint& p : s.path) {
    if (p.person_known) {
      run.push_back(p.person);
    } else {
      flush();
    }
  }
  flush();
}

void path_layer(std::string& out, const SessionSummary& s, const View& v, const std::string& lang) {
  if (s.path.size() < 2) return;
  out += "<g fill='none' stroke-width='4' stroke-linecap='round' stroke-linejoin='round'>\n";
  std::size_t i = 1;
  while (i < s.path.size()) {
    // One polyline per run of segments with the same steering step (a segment takes its end
    // point's: the most the robot steered since the previous point). Not R_c itself: along a
    // corridor wall R_c is low while the person walks freely.
    const int step = steering_step(s.path[i]);
    std::string pts = fmt("%.1f,%.1f", v.px(s.path[i - 1].position.x), v.py(s.path[i - 1].position.y));
    while (i < s.path.size() && steering_step(s.path[i]) == step) {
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
  out += fmt("<text x='%.1f' y='%.1f' font-size='13' font-weight='bold' text-anchor='end'>", v.px(a.x) - 10,
             v.py(a.y) + 20) +
         xml_escape(text::phrase(lang, "start")) + "</text>\n";
  out += fmt("<circle cx='%.1f' cy='%.1f' r='7' fill='#000'/>\n", v.px(b.x), v.py(b.y));
  out += fmt("<text x='%.1f' y='%.1f' font-size='13' font-weight='bold' text-anchor='end'>", v.px(b.x) - 10,
             v.py(b.y) + 20) +
         xml_escape(text::phrase(lang, "end")) + "</text>\n";
}

// The cause of a takeover or a stop: a thin line from where the robot was to the obstacle it
// saw nearest, and a filled dot on the obstacle.
void cause(std::string& out, Vec2 robot, const ObstacleSighting& o, const View& v) {
  if (!o.known) return;
  out += fmt("<line x1='%.1f' y1='%.1f' x2='%.1f' y2='%.1f' stroke='%s' stroke-width='1.5'/>\n", v.px(robot.x),
             v.py(robot.y), v.px(o.position.x), v.py(o.position.y), kCause);
  out += fmt("<circle cx='%.1f' cy='%.1f' r='5' fill='%s' stroke='#fff' stroke-width='1'/>\n", v.px(o.position.x),
             v.py(o.position.y), kCause);
}

void stop_sign(std::string& out, double x, double y, double r, const char* fill) {
  std::string pts;
  for (int k = 0; k < 8; ++k) {
    const double a = (k + 0.5) * 0.7853981633974483;  // pi / 4
    pts += fmt("%.1f,%.1f ", x + r * std::cos(a), y + r * std::sin(a));
  }
  out += fmt("<polygon fill='%s' stroke='#fff' stroke-width='1' points='%s'/>", fill, pts.c_str());
}

void fault_sign(std::string& out, double x, double y, double r) {
  out += fmt("<polygon fill='#f0c000' stroke='#804000' stroke-width='1.2' points='%.1f,%.1f %.1f,%.1f %.1f,%.1f'/>", x,
             y - r, x + r, y + 0.8 * r, x - r, y + 0.8 * r);
}

const char* variant_of(const SessionSummary& s) {
  return s.info.mode == ControlMode::follow ? "follow" : "";
}

void marks_layer(std::string& out, const SessionSummary& s, const View& v, const std::string& lang, double plot_h) {
  for (const TakeoverEpisode& e : s.takeover_episodes) cause(out, e.position, e.obstacle, v);
  for (const StatusEpisode& e : s.status_episodes) {
    if (stage_of(e.status) == 2) cause(out, e.position, e.obstacle, v);
  }
  int n = 0;
  std::vector<Vec2> labels;
  for (const TakeoverEpisode& e : s.takeover_episodes) {
    ++n;
    const std::string tip = text::fill(text::phrase(lang, "tip.takeover", variant_of(s)),
                                       {{"number", std::to_string(n)},
                                       {"clock", text::clock(e.start_s)},
                                       {"time", text::duration(lang, e.duration_s)},
                                       {"percent", percent(1.0 - e.min_compliance)}});
    out += fmt("<circle cx='%.1f' cy='%.1f' r='11' fill='none' stroke='#d01010' stroke-width='3'>", v.px(e.position.x),
               v.py(e.position.y)) +
           "<title>" + xml_escape(tip) + "</title></circle>\n";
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
    const std::string tip = text::say(lang, "tip.still",
                                      {{"time", text::duration(lang, e.duration_s)}, {"clock", text::clock(e.start_s)}});
    out += fmt("<rect x='%.1f' y='%.1f' width='12' height='12' fill='#2060d0' stroke='#fff' stroke-width='1.5'>",
               v.px(e.position.x) - 6, v.py(e.position.y) - 6) +
           "<title>" + xml_escape(tip) + "</title></rect>\n";
  }
  // Safety stops below the path, faults above it and on top (there are few of them).
  std::vector<const StatusEpisode*> order;
  for (const StatusEpisode& e : s.status_episodes) {
    if (stage_of(e.status) == 2) order.push_back(&e);
  }
  for (const StatusEpisode& e : s.status_episodes) {
    if (stage_of(e.status) != 2) order.push_back(&e);
  }
  for (const StatusEpisode* ep : order) {
    const StatusEpisode& e = *ep;
    const bool safety = stage_of(e.status) == 2;
    const double x = v.px(e.position.x), y = v.py(e.position.y) + (safety ? 16 : -20);
    out += "<g>";
    if (safety) {
      stop_sign(out, x, y, 8, "#c00000");
    } else {
      fault_sign(out, x, y, 10);
    }
    const std::string tip = text::say(lang, "tip.stop",
                                      {{"clock", text::clock(e.start_s)},
                                       {"time", text::duration(lang, e.duration_s)},
                                       {"reason", story_reason(lang, e.status)}});
    out += "<title>" + xml_escape(tip) + "</title></g>\n";
  }
  if (s.clearance_known) {
    const double x = v.px(s.min_clearance_position.x), y = v.py(s.min_clearance_position.y);
    out += fmt("<path d='M %.1f %.1f l 14 14 m 0 -14 l -14 14' stroke='#a000a0' stroke-width='3'/>\n", x - 7, y - 7);
  }
  // Scale bar: 1 m in the plot's lower-left corner.
  const double bx = kMargin + 10, by = kMargin + plot_h - 12;
  out += fmt("<path d='M %.1f %.1f h %.1f' stroke='#000' stroke-width='3'/>\n", bx, by, v.scale);
  out += fmt("<text x='%.1f' y='%.1f' font-size='12'>", bx, by - 6) + xml_escape(text::phrase(lang, "scale")) +
         "</text>\n";
}

// Words per line at 13 px DejaVu Sans in the panel's width (about 7 px a character).
// A unit stays on the line of its number ("3 s)." never starts a line).
bool is_unit(const std::string& w) {
  const std::size_t end = w.find_first_of(").,;:");
  const std::string u = w.substr(0, end);
  for (const char* unit : {"s", "m", "N", "%", "\u00b0C", "min", "h", "m/s"}) {
    if (u == unit) return true;
  }
  return false;
}

std::vector<std::string> wrap(const std::string& s, std::size_t width) {
  std::vector<std::string> words;
  std::size_t i = 0;
  while (i < s.size()) {
    const std::size_t j = std::min(s.find(' ', i), s.size());
    std::string word = s.substr(i, j - i);
    if (!words.empty() && is_unit(word)) {
      words.back() += " " + word;
    } else {
      words.push_back(std::move(word));
    }
    i = j + 1;
  }
  std::vector<std::string> lines;
  std::string line;
  for (const std::string& word : words) {
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      lines.push_back(line);
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

// Returns the y below the last line.
double panel(std::string& out, const std::vector<StoryLine>& story, double x, double y) {
  for (const StoryLine& l : story) {
    const int size = l.kind == StoryLine::title ? 18 : l.kind == StoryLine::heading ? 14 : 13;
    const char* weight = l.kind == StoryLine::text ? "normal" : "bold";
    if (l.kind == StoryLine::heading) y += 8;
    const std::size_t width = l.kind == StoryLine::title ? 44 : l.kind == StoryLine::heading ? 62 : 68;
    const double indent = l.indent ? 14 : 0;
    for (const std::string& w : wrap(l.words, width - (l.indent ? 2 : 0))) {
      out += fmt("<text x='%.0f' y='%.0f' font-size='%d' font-weight='%s'>", x + indent, y, size, weight) +
             xml_escape(w) + "</text>\n";
      y += size + 5;
    }
    y += 2;
  }
  return y;
}

double legend(std::string& out, const SessionSummary& s, const SessionConfig& c, const SessionTruth* truth, double x,
              double y) {
  const std::string& lang = c.language;
  const char* variant = variant_of(s);
  y += 12;
  out += fmt("<text x='%.0f' y='%.0f' font-size='14' font-weight='bold'>", x, y) +
         xml_escape(text::phrase(lang, "legend")) + "</text>\n";
  y += 20;
  for (int k = 0; k <= 10; ++k)
    out += fmt("<rect x='%.0f' y='%.0f' width='22' height='12' fill='%s'/>\n", x + 22.0 * k, y - 12,
               compliance_colour(1.0 - k / 10.0).c_str());
  y += 14;
  out += fmt("<text x='%.0f' y='%.0f' font-size='12'>", x, y) +
         xml_escape(text::phrase(lang, "legend.person_steers", variant)) + "</text>\n";
  // The right end's words on their own line: both may be longer than half the bar.
  y += 14;
  out += fmt("<text x='%.0f' y='%.0f' font-size='12' text-anchor='end'>", x + 242, y) +
         xml_escape(text::phrase(lang, "legend.robot_steers", variant)) + "</text>\n";
  y += 24;
  auto item = [&](const std::string& symbol, const std::string& words) {
    out += symbol;
    out += fmt("<text x='%.0f' y='%.0f' font-size='13'>", x + 26, y) + xml_escape(words) + "</text>\n";
    y += 22;
  };
  item(fmt("<circle cx='%.0f' cy='%.0f' r='8' fill='none' stroke='#d01010' stroke-width='3'/>\n", x + 9, y - 5),
       text::phrase(lang, "legend.takeover", variant));
  item(fmt("<line x1='%.0f' y1='%.0f' x2='%.0f' y2='%.0f' stroke='%s' stroke-width='1.5'/>"
           "<circle cx='%.0f' cy='%.0f' r='5' fill='%s'/>\n",
           x, y - 5, x + 14, y - 5, kCause, x + 14, y - 5, kCause),
       text::phrase(lang, "legend.cause", variant));
  item(fmt("<circle cx='%.0f' cy='%.0f' r='2' fill='%s'/><circle cx='%.0f' cy='%.0f' r='2' fill='%s'/>"
           "<circle cx='%.0f' cy='%.0f' r='2' fill='%s'/>\n",
           x + 3, y - 4, kNear, x + 9, y - 7, kNear, x + 15, y - 3, kNear),
       text::say(lang, "legend.near", {{"distance", text::number(lang, c.obstacle_near_m, 1)}}));
  item(fmt("<rect x='%.0f' y='%.0f' width='12' height='12' fill='#2060d0'/>\n", x + 3, y - 11),
       text::phrase(lang, "legend.still", variant));
  std::string sign;
  stop_sign(sign, x + 9, y - 5, 8, "#c00000");
  item(sign + "\n", text::phrase(lang, "legend.safety"));
  sign.clear();
  fault_sign(sign, x + 9, y - 5, 9);
  item(sign + "\n", text::phrase(lang, "legend.fault"));
  item(fmt("<path d='M %.0f %.0f l 12 12 m 0 -12 l -12 12' stroke='#a000a0' stroke-width='3'/>\n", x + 3, y - 11),
       text::phrase(lang, "legend.closest"));
  if (s.person_tracked_s > 0.0) {
    item(fmt("<path d='M %.0f %.0f h 18' stroke='%s' stroke-width='2.5'/>\n", x, y - 5, kFollowed),
         text::phrase(lang, "legend.followed"));
  }
  if (truth && !truth->obstacles.empty()) {
    item(fmt("<rect x='%.0f' y='%.0f' width='14' height='12' fill='%s' fill-opacity='0.25' stroke='%s' "
             "stroke-width='2' stroke-dasharray='5,3'/>\n",
             x + 2, y - 11, kTruth, kTruth),
         text::phrase(lang, "legend.truth_obstacle"));
  }
  if (truth && !truth->people_paths.empty()) {
    item(fmt("<path d='M %.0f %.0f h 18' stroke='%s' stroke-width='2' stroke-dasharray='2,4'/>\n", x, y - 5, kTruth),
         text::phrase(lang, "legend.truth_people"));
  }
  item(fmt("<rect x='%.0f' y='%.0f' width='12' height='12' fill='#7a7a7a'/>\n", x + 3, y - 11),
       text::phrase(lang, "legend.map"));
  return y;
}

}  // namespace

std::string session_svg_text(const SessionSummary& s, const SessionConfig& config, const OccupancyGrid* map,
                             const std::string& title, const SessionTruth* truth) {
  const std::string& lang = config.language;
  double plot_h = kPlotH;
  const View v = make_view(s, map, plot_h);
  const std::vector<StoryLine> story = session_story(s, config, title, truth);
  // The panel first, on its own, to size the picture to the longer of plot and text.
  const double px = kMargin + kPlotW + 24;
  std::string words;
  const double text_end = panel(words, story, px, kMargin + 18);
  // The legend under the plot, where a wide, low walk leaves room.
  const double legend_end = legend(words, s, config, truth, kMargin + 4, kMargin + plot_h + 12);
  const double W = kMargin * 2 + kPlotW + 24 + kPanelW, H = std::max(text_end, legend_end) + kMargin;

  std::string out;
  out += "<?xml version='1.0' encoding='UTF-8'?>\n";
  out +=
      fmt("<svg xmlns='http://www.w3.org/2000/svg' width='%.0f' height='%.0f' viewBox='0 0 %.0f %.0f' "
          "font-family='DejaVu Sans, Arial, sans-serif'>\n",
          W, H, W, H);
  out += "<title>" + xml_escape(story.empty() ? title : story.front().words) + "</title>\n";
  out += fmt("<rect x='0' y='0' width='%.0f' height='%.0f' fill='#ffffff'/>\n", W, H);
  out += fmt("<clipPath id='plot'><rect x='%.0f' y='%.0f' width='%.0f' height='%.0f'/></clipPath>\n", kMargin, kMargin,
             kPlotW, plot_h);
  out += "<g clip-path='url(#plot)'>\n";
  if (map) svg::map_layer(out, *map, v, svg::MapStyle{});
  truth_layer(out, truth, v);
  near_layer(out, s, v);
  followed_layer(out, s, v);
  path_layer(out, s, v, lang);
  marks_layer(out, s, v, lang, plot_h);
  out += "</g>\n";
  out += fmt("<rect x='%.0f' y='%.0f' width='%.0f' height='%.0f' fill='none' stroke='#999'/>\n", kMargin, kMargin,
             kPlotW, plot_h);
  out += words;
  out += "</svg>\n";
  return out;
}

}  // namespace walkmate::session
