#include "walkmate/bench/scenario_writer.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

namespace walkmate::bench {

namespace {

// Fixed decimals with trailing zeros dropped; -0 is written 0.
std::string num(double v, int decimals = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

std::string angle(double v) { return num(v, 4); }

std::string point(Vec2 p) { return "{x: " + num(p.x) + ", y: " + num(p.y) + "}"; }

std::string pose(const Pose2& p) { return "{x: " + num(p.x) + ", y: " + num(p.y) + ", yaw: " + angle(p.yaw) + "}"; }

// A string that YAML reads back as the same plain text (names, kinds and paths need no quoting
// unless they hold YAML's indicators).
std::string text(const std::string& s) {
  const bool plain = !s.empty() && s.find_first_of(":#{}[],&*!|>'\"%@`") == std::string::npos && s.front() != ' ' &&
                     s.back() != ' ' && s.front() != '-' && s.front() != '?';
  if (plain) return s;
  std::string q = "\"";
  for (const char c : s) q += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return q + "\"";
}

const char* kind_name(ObstacleSpec::Type t) {
  return t == ObstacleSpec::Type::box ? "box" : t == ObstacleSpec::Type::cylinder ? "cylinder" : "moving";
}

const char* fault_kind(FaultSpec::Kind k) {
  switch (k) {
    case FaultSpec::Kind::dropout: return "dropout";
    case FaultSpec::Kind::stale: return "stale";
    case FaultSpec::Kind::noise: return "noise";
    case FaultSpec::Kind::ghost: return "ghost";
    case FaultSpec::Kind::freeze: return "freeze";
  }
  return "?";
}

void write_obstacle(std::ostringstream& o, const ObstacleSpec& ob) {
  o << "  - {type: " << kind_name(ob.type);
  if (ob.type == ObstacleSpec::Type::box) {
    o << ", x: " << num(ob.pose.x) << ", y: " << num(ob.pose.y) << ", yaw: " << angle(ob.pose.yaw)
      << ", size_x: " << num(ob.size_x) << ", size_y: " << num(ob.size_y) << "}\n";
  } else if (ob.type == ObstacleSpec::Type::cylinder) {
    o << ", x: " << num(ob.pose.x) << ", y: " << num(ob.pose.y) << ", radius: " << num(ob.radius) << "}\n";
  } else {
    o << ", radius: " << num(ob.radius) << ", waypoints: [";
    for (std::size_t i = 0; i < ob.waypoints.size(); ++i) {
      const TimedWaypoint& w = ob.waypoints[i];
      o << (i ? ",\n      " : "") << "{x: " << num(w.x) << ", y: " << num(w.y) << ", t: " << num(w.t, 2) << "}";
    }
    o << "]}\n";
  }
}

void write_user(std::ostringstream& o, const UserSpec& u) {
  o << "user:\n";
  o << "  profile: " << to_string(u.profile) << "\n";
  o << "  force_scale: " << num(u.force_scale) << "\n";
  if (u.speed) o << "  speed: " << num(*u.speed) << "\n";
  o << "  contact: " << to_string(u.contact) << "\n";
  if (u.start) o << "  start: " << point(*u.start) << "\n";
  if (u.track) {
    const TrackSpec& t = *u.track;
    o << "  track:\n";
    o << "    file: " << text(t.file) << "\n";
    o << "    id: " << t.id << "\n";
    o << "    frame_dt: " << num(t.frame_dt, 4) << "\n";
    o << "    time_scale: " << num(t.time_scale) << "\n";
    o << "    transform: " << pose(t.transform) << "\n";
  }
}

void write_crowd(std::ostringstream& o, const CrowdSpec& c, const std::optional<TrackSpec>& track) {
  std::vector<std::string> keys;
  // Keys the user's track already gives are left to their defaults.
  if (!track || c.file != track->file) keys.push_back("file: " + text(c.file));
  if (!track || c.frame_dt != track->frame_dt) keys.push_back("frame_dt: " + num(c.frame_dt, 4));
  if (!track || c.time_scale != track->time_scale) keys.push_back("time_scale: " + num(c.time_scale));
  if (track && c.transform.x != track->transform.x) keys.push_back("transform: " + pose(c.transform));
  if (!track && (c.transform.x != 0.0 || c.transform.y != 0.0 || c.transform.yaw != 0.0)) {
    keys.push_back("transform: " + pose(c.transform));
  }
  if (c.start_frame) keys.push_back("start_frame: " + num(*c.start_frame));
  if (c.radius != 0.25) keys.push_back("radius: " + num(c.radius));
  if (c.within_m) keys.push_back("within_m: " + num(*c.within_m));
  if (c.max_people) keys.push_back("max_people: " + std::to_string(*c.max_people));
  if (!c.exclude.empty()) {
    std::string ids;
    for (const long long id : c.exclude) ids += (ids.empty() ? "" : ", ") + std::to_string(id);
    keys.push_back("exclude: [" + ids + "]");
  }
  std::string body;
  for (const std::string& k : keys) body += (body.empty() ? "" : ", ") + k;
  o << "crowd: {" << body << "}\n";
}

void write_expect(std::ostringstream& o, const ExpectSpec& e) {
  std::string body, sep;
  auto add = [&](const std::string& kv) {
    body += sep + kv;
    sep = ", ";
  };
  if (e.success) add(std::string("success: ") + (*e.success ? "true" : "false"));
  if (e.collisions) add("collisions: " + std::to_string(*e.collisions));
  if (e.min_clearance_m) add("min_clearance_m: " + num(*e.min_clearance_m));
  if (e.min_agreement) add("min_agreement: " + num(*e.min_agreement));
  if (e.max_time_s) add("max_time_s: " + num(*e.max_time_s));
  if (!body.empty()) o << "expect: {" << body << "}\n";
}

}  // namespace

std::string scenario_yaml(const Scenario& s, const std::vector<std::string>& comment) {
  std::ostringstream o;
  for (const std::string& line : comment) o << "# " << line << "\n";
  o << "version: 1\n";
  o << "name: " << text(s.name) << "\n";
  if (!s.kind.empty()) o << "kind: " << text(s.kind) << "\n";
  o << "map: " << text(s.map) << "\n";
  o << "start: " << pose(s.start) << "\n";
  o << "mode: " << to_string(s.mode) << "\n";
  if (!s.route.empty()) {
    o << "route:\n";
    for (const Vec2& p : s.route) o << "  - " << point(p) << "\n";
  }
  o << "goal_tolerance: " << num(s.goal_tolerance) << "\n";
  o << "duration: " << num(s.duration, 1) << "\n";
  o << "seed: " << s.seed << "\n";
  write_user(o, s.user);
  if (!s.obstacles.empty()) {
    o << "obstacles:\n";
    for (const ObstacleSpec& ob : s.obstacles) write_obstacle(o, ob);
  }
  if (s.crowd) write_crowd(o, *s.crowd, s.user.track);
  const LimitsSpec defaults;
  if (s.limits.max_speed != defaults.max_speed || s.limits.max_accel != defaults.max_accel) {
    o << "limits: {max_speed: " << num(s.limits.max_speed) << ", max_accel: " << num(s.limits.max_accel) << "}\n";
  }
  if (!s.faults.empty()) {
    o << "faults:\n";
    for (const FaultSpec& f : s.faults) {
      o << "  - {sensor: " << f.sensor << ", from: " << num(f.from, 2) << ", to: " << num(f.to, 2)
        << ", kind: " << fault_kind(f.kind) << "}\n";
    }
  }
  write_expect(o, s.expect);
  return o.str();
}

}  // namespace walkmate::bench
