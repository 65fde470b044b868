#include "walkmate_ros/naoqi_adapter.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "walkmate/core/status.hpp"

namespace walkmate::naoqi {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

int find_name(const std::vector<std::string>& names, const char* wanted) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == wanted) return static_cast<int>(i);
  }
  return -1;
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "none" : s;
}

int layout_index(const std::vector<BumperSpec>& bumpers, const char* name) {
  for (std::size_t i = 0; i < bumpers.size(); ++i) {
    if (bumpers[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

/// Range along a beam from the laser (origin o, unit direction u, base frame) to the point at
/// distance `dist` from base_footprint's origin: |o + r u| = dist, the far root.
double range_along_beam(Vec2 o, Vec2 u, double dist) {
  const double b = dot(o, u);
  const double disc = b * b - squared_norm(o) + dist * dist;
  if (disc < 0.0) return std::numeric_limits<double>::quiet_NaN();
  return -b + std::sqrt(disc);
}

Vec2 beam_direction(const LaserSpec& spec, int i) {
  const double a = spec.base_T_sensor.yaw + spec.beam_angle(i);
  return {std::cos(a), std::sin(a)};
}

/// The merged scan's float for a laser range: the distance from base_footprint, nudged by a few
/// ulps when needed so that range_along_beam gives back exactly the same float.
float merged_range(const LaserSpec& spec, int i, float r) {
  if (!std::isfinite(r)) return r;
  const Vec2 o = spec.base_T_sensor.position();
  const Vec2 u = beam_direction(spec, i);
  const float d = static_cast<float>(norm(o + u * static_cast<double>(r)));
  float lo = d, hi = d;
  for (int step = 0; step < 16; ++step) {
    if (static_cast<float>(range_along_beam(o, u, static_cast<double>(lo))) == r) return lo;
    if (static_cast<float>(range_along_beam(o, u, static_cast<double>(hi))) == r) return hi;
    lo = std::nextafter(lo, -kInf);
    hi = std::nextafter(hi, kInf);
  }
  return d;
}

}  // namespace

const std::array<const char*, kJointCount>& pepper_joint_names() noexcept {
  static const std::array<const char*, kJointCount> names = {"KneePitch", "HipPitch", "HipRoll", "HeadYaw", "HeadPitch"};
  return names;
}

std::string joint_diagnostic_name(JointId j) {
  return std::string("naoqi_driver_joints:") + pepper_joint_names()[static_cast<std::size_t>(j)];
}

// --- lasers -------------------------------------------------------------------------------------

int naoqi_scan_block(const LaserSpec& spec) noexcept {
  if (spec.name == "laser_right") return 0;
  if (spec.name == "laser_front") return 23;
  if (spec.name == "laser_left") return 46;
  return -1;
}

std::string lasers_from_naoqi_scan(const LaserScanData& scan, const SensorLayout& layout,
                                   std::array<LaserFrame, kMaxLasers>& frames, std::array<bool, kMaxLasers>& filled) {
  filled.fill(false);
  if (scan.ranges.size() != static_cast<std::size_t>(kNaoqiScanBeams)) {
    return "laser: ranges has " + std::to_string(scan.ranges.size()) + " values, naoqi_driver's merged scan has " +
           std::to_string(kNaoqiScanBeams);
  }
  if (std::fabs(scan.angle_min + kNaoqiScanAngle) > 1e-3f || std::fabs(scan.angle_max - kNaoqiScanAngle) > 1e-3f) {
    return "laser: angle_min = " + number(scan.angle_min) + ", angle_max = " + number(scan.angle_max) +
           ": naoqi_driver's merged scan spans -2.0944..2.0944 rad";
  }
  std::string error;
  for (std::size_t l = 0; l < layout.lasers.size() && l < frames.size(); ++l) {
    const LaserSpec& spec = layout.lasers[l];
    const int block = naoqi_scan_block(spec);
    if (block < 0) continue;
    if (spec.beam_count != 15) {
      return "laser: layout laser " + spec.name + " has " + std::to_string(spec.beam_count) +
             " beams, naoqi_driver's scan carries 15";
    }
    LaserFrame& f = frames[l];
    f.beam_count = spec.beam_count;
    const Vec2 o = spec.base_T_sensor.position();
    for (int i = 0; i < spec.beam_count; ++i) {
      const float d = scan.ranges[static_cast<std::size_t>(block + i)];
      if (std::isinf(d) || std::isnan(d) || d < 0.0f) {
        f.ranges[static_cast<std::size_t>(i)] = d;  // no return stays +inf; invalid values reach the step's check
        continue;
      }
      const double r = range_along_beam(o, beam_direction(spec, i), static_cast<double>(d));
      if (std::isnan(r) && error.empty()) {
        error = "laser: ranges[" + std::to_string(block + i) + "] = " + number(d) + ": closer to base_footprint than " +
                spec.name + " itself";
      }
      f.ranges[static_cast<std::size_t>(i)] = static_cast<float>(r);
    }
    filled[l] = true;
  }
  return error;
}

LaserScanData naoqi_scan_from_lasers(const std::array<LaserFrame, kMaxLasers>& frames, const SensorLayout& layout,
                                     double stamp) {
  LaserScanData s;
  s.stamp = stamp;
  s.frame_id = "base_footprint";
  s.angle_min = -kNaoqiScanAngle;
  s.angle_max = kNaoqiScanAngle;
  s.angle_increment = 2.0f * kNaoqiScanAngle / static_cast<float>(kNaoqiScanBeams);
  s.range_min = 0.1f;
  s.range_max = 3.0f;
  s.ranges.assign(static_cast<std::size_t>(kNaoqiScanBeams), -1.0f);
  for (std::size_t l = 0; l < layout.lasers.size() && l < frames.size(); ++l) {
    const LaserSpec& spec = layout.lasers[l];
    const int block = naoqi_scan_block(spec);
    if (block < 0) continue;
    for (int i = 0; i < std::min(spec.beam_count, frames[l].beam_count); ++i) {
      s.ranges[static_cast<std::size_t>(block + i)] = merged_range(spec, i, frames[l].ranges[static_cast<std::size_t>(i)]);
    }
  }
  return s;
}

std::string laser_from_scan(const LaserScanData& scan, const LaserSpec& spec, LaserFrame& frame) {
  if (scan.ranges.size() != static_cast<std::size_t>(spec.beam_count)) {
    return spec.name + ": ranges has " + std::to_string(scan.ranges.size()) + " values, the layout has " +
           std::to_string(spec.beam_count) + " beams";
  }
  const double increment = spec.fov_rad / spec.beam_count;
  if (std::fabs(static_cast<double>(scan.angle_min) - spec.beam_angle(0)) > 1e-4 ||
      std::fabs(static_cast<double>(scan.angle_increment) - increment) > 1e-4) {
    return spec.name + ": angle_min = " + number(scan.angle_min) + ", angle_increment = " + number(scan.angle_increment) +
           ": the layout's beams start at " + number(spec.beam_angle(0)) + " every " + number(increment) + " rad";
  }
  frame.beam_count = spec.beam_count;
  std::copy(scan.ranges.begin(), scan.ranges.end(), frame.ranges.begin());
  return {};
}

LaserScanData scan_from_laser(const LaserFrame& frame, const LaserSpec& spec, double stamp) {
  LaserScanData s;
  s.stamp = stamp;
  s.frame_id = spec.name;
  s.angle_min = static_cast<float>(spec.beam_angle(0));
  s.angle_max = static_cast<float>(spec.beam_angle(spec.beam_count - 1));
  s.angle_increment = static_cast<float>(spec.fov_rad / spec.beam_count);
  s.range_min = static_cast<float>(spec.range_min_m);
  s.range_max = static_cast<float>(spec.range_max_m);
  s.ranges.assign(frame.ranges.begin(), frame.ranges.begin() + std::max(0, std::min(frame.beam_count, kMaxBeamsPerLaser)));
  return s;
}

// --- sonars and infrared ------------------------------------------------------------------------

std::string sonar_from_range(const RangeData& range, SonarReading& reading) {
  if (range.radiation_type != 0) {
    return range.frame_id + ": radiation_type = " + std::to_string(range.radiation_type) + ": a sonar is ULTRASOUND (0)";
  }
  reading.range = range.range;  // +inf or beyond max: no echo; NaN or negative: the step rejects it
  return {};
}

RangeData range_from_sonar(const SonarReading& reading, const SonarSpec& spec, double stamp) {
  RangeData r;
  r.stamp = stamp;
  r.frame_id = spec.name;
  r.radiation_type = 0;
  r.field_of_view = static_cast<float>(spec.cone_rad);
  r.min_range = static_cast<float>(spec.range_min_m);
  r.max_range = static_cast<float>(spec.range_max_m);
  r.range = reading.range;
  return r;
}

std::string infrared_from_range(const RangeData& range, bool& detected) {
  if (range.radiation_type != 1) {
    return range.frame_id + ": radiation_type = " + std::to_string(range.radiation_type) + ": an infrared spot is INFRARED (1)";
  }
  if (std::isnan(range.range)) return range.frame_id + ": range = nan";
  detected = range.range <= range.max_range;  // -inf: a detection at the fixed distance
  return {};
}

RangeData range_from_infrared(bool detected, const InfraredSpec& spec, double stamp) {
  RangeData r;
  r.stamp = stamp;
  r.frame_id = spec.name;
  r.radiation_type = 1;
  r.field_of_view = 0.0f;
  r.min_range = r.max_range = static_cast<float>(spec.range_m);
  r.range = detected ? -kInf : kInf;
  return r;
}

// --- joints -------------------------------------------------------------------------------------

std::string apply_joint_states(const JointStateData& msg, JointSignals& joints) {
  if (msg.position.size() != msg.name.size() || msg.effort.size() != msg.name.size()) {
    return "joint_states: " + std::to_string(msg.name.size()) + " names but " + std::to_string(msg.position.size()) +
           " positions and " + std::to_string(msg.effort.size()) + " efforts (the effort is the motor current)";
  }
  for (int j = 0; j < kJointCount; ++j) {
    const char* name = pepper_joint_names()[static_cast<std::size_t>(j)];
    const int k = find_name(msg.name, name);
    if (k < 0) return std::string("joint_states: no joint ") + name + " (names: " + joined(msg.name) + ")";
    JointState& s = joints.joints[static_cast<std::size_t>(j)];
    s.sensed = msg.position[static_cast<std::size_t>(k)];
    s.current = std::fabs(msg.effort[static_cast<std::size_t>(k)]);
  }
  return {};
}

std::string apply_joint_commands(const JointStateData& msg, JointSignals& joints) {
  if (msg.position.size() != msg.name.size()) {
    return "joint_commands: " + std::to_string(msg.name.size()) + " names but " + std::to_string(msg.position.size()) +
           " positions";
  }
  for (int j = 0; j < kJointCount; ++j) {
    const char* name = pepper_joint_names()[static_cast<std::size_t>(j)];
    const int k = find_name(msg.name, name);
    if (k < 0) return std::string("joint_commands: no joint ") + name + " (names: " + joined(msg.name) + ")";
    joints.joints[static_cast<std::size_t>(j)].commanded = msg.position[static_cast<std::size_t>(k)];
  }
  return {};
}

std::string apply_joint_diagnostics(const std::vector<JointDiagnosticData>& statuses, JointSignals& joints) {
  for (const JointDiagnosticData& st : statuses) {
    for (int j = 0; j < kJointCount; ++j) {
      if (st.name != joint_diagnostic_name(static_cast<JointId>(j))) continue;
      JointState& s = joints.joints[static_cast<std::size_t>(j)];
      bool have_status = false;
      for (const auto& [key, value] : st.values) {
        char* end = nullptr;
        const double v = std::strtod(value.c_str(), &end);
        const bool parsed = end != value.c_str() && *end == '\0';
        if (key == "Temperature") {
          if (!parsed) return "diagnostics: " + st.name + " Temperature = '" + value + "': not a number";
          s.temperature = v;
        } else if (key == "TemperatureStatus") {
          if (!parsed || v != std::floor(v) || v < 0.0 || v > 3.0) {
            return "diagnostics: " + st.name + " TemperatureStatus = '" + value + "': expected 0, 1, 2 or 3";
          }
          s.temperature_status = static_cast<int>(v);
          have_status = true;
        }
      }
      if (!have_status) s.temperature_status = st.level <= 0 ? 0 : (st.level == 1 ? 1 : 3);
    }
  }
  return {};
}

JointStateData joint_states_from(const JointSignals& joints, double stamp) {
  JointStateData m;
  m.stamp = stamp;
  for (int j = 0; j < kJointCount; ++j) {
    m.name.emplace_back(pepper_joint_names()[static_cast<std::size_t>(j)]);
    m.position.push_back(joints.joints[static_cast<std::size_t>(j)].sensed);
    m.effort.push_back(joints.joints[static_cast<std::size_t>(j)].current);
  }
  return m;
}

JointStateData joint_commands_from(const JointSignals& joints, double stamp) {
  JointStateData m;
  m.stamp = stamp;
  for (int j = 0; j < kJointCount; ++j) {
    m.name.emplace_back(pepper_joint_names()[static_cast<std::size_t>(j)]);
    m.position.push_back(joints.joints[static_cast<std::size_t>(j)].commanded);
  }
  return m;
}

std::vector<JointDiagnosticData> joint_diagnostics_from(const JointSignals& joints) {
  std::vector<JointDiagnosticData> out;
  for (int j = 0; j < kJointCount; ++j) {
    const JointState& s = joints.joints[static_cast<std::size_t>(j)];
    JointDiagnosticData d;
    d.name = joint_diagnostic_name(static_cast<JointId>(j));
    d.level = s.temperature_status == 0 ? 0 : (s.temperature_status == 1 ? 1 : 2);
    // %.17g: the temperature reads back as the same double.
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", s.temperature);
    d.values = {{"Temperature", buf}, {"TemperatureStatus", std::to_string(s.temperature_status)}};
    out.push_back(std::move(d));
  }
  return out;
}

// --- touch --------------------------------------------------------------------------------------

std::string apply_touch_event(const TouchEvent& event, const SensorLayout& layout, ContactSensors& contacts) {
  switch (event.kind) {
    case TouchKind::bumper: {
      static const char* names[] = {"bumper_front_right", "bumper_front_left", "bumper_back"};
      if (event.which > 2) return "bumper: bumper = " + std::to_string(event.which) + ": expected right 0, left 1 or back 2";
      const int i = layout_index(layout.bumpers, names[event.which]);
      if (i < 0 || i >= kMaxBumpers) return std::string("bumper: the sensor layout has no ") + names[event.which];
      contacts.bumpers[static_cast<std::size_t>(i)] = event.pressed;
      return {};
    }
    case TouchKind::head:
      switch (event.which) {
        case 1: contacts.head_front = event.pressed; return {};
        case 2: contacts.head_middle = event.pressed; return {};
        case 3: contacts.head_rear = event.pressed; return {};
        default: return "head_touch: button = " + std::to_string(event.which) + ": expected FRONT 1, MIDDLE 2 or REAR 3";
      }
    case TouchKind::hand:
      if (event.which > 5) return "hand_touch: hand = " + std::to_string(event.which) + ": expected 0..5";
      return {};
  }
  return "touch: unknown kind";
}

std::vector<TouchEvent> touch_events_between(const ContactSensors& before, const ContactSensors& after,
                                             const SensorLayout& layout) {
  std::vector<TouchEvent> events;
  static const char* names[] = {"bumper_front_right", "bumper_front_left", "bumper_back"};
  for (std::uint8_t which = 0; which < 3; ++which) {
    const int i = layout_index(layout.bumpers, names[which]);
    if (i < 0 || i >= kMaxBumpers) continue;
    const auto k = static_cast<std::size_t>(i);
    if (before.bumpers[k] != after.bumpers[k]) events.push_back({TouchKind::bumper, which, after.bumpers[k]});
  }
  if (before.head_front != after.head_front) events.push_back({TouchKind::head, 1, after.head_front});
  if (before.head_middle != after.head_middle) events.push_back({TouchKind::head, 2, after.head_middle});
  if (before.head_rear != after.head_rear) events.push_back({TouchKind::head, 3, after.head_rear});
  return events;
}

// --- odometry, TF and the map -------------------------------------------------------------------

double yaw_from_quaternion(double x, double y, double z, double w) noexcept {
  return std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
}

std::array<double, 4> quaternion_from_yaw(double yaw) noexcept {
  double z = std::sin(0.5 * yaw), w = std::cos(0.5 * yaw);
  // Of the quaternions a few ulps from the exact one, one whose yaw reads back as the same double
  // (when there is one): a recorded pose then replays bit for bit.
  for (int dz = 0; dz <= 8; ++dz) {
    for (int dw = 0; dw <= 8; ++dw) {
      for (const double sz : {1.0, -1.0}) {
        for (const double sw : {1.0, -1.0}) {
          double zz = z, ww = w;
          for (int k = 0; k < dz; ++k) zz = std::nextafter(zz, sz * 2.0);
          for (int k = 0; k < dw; ++k) ww = std::nextafter(ww, sw * 2.0);
          if (yaw_from_quaternion(0.0, 0.0, zz, ww) == yaw) return {0.0, 0.0, zz, ww};
        }
      }
    }
  }
  return {0.0, 0.0, z, w};
}

std::string check_odometry(const OdometryData& odom) {
  if (!is_finite(odom.odom_T_base)) return "odom: pose is not finite";
  if (!is_finite(odom.twist)) return "odom: twist is not finite";
  return {};
}

OccupancyGrid grid_from_map(const MapData& map, std::string& error) {
  error.clear();
  if (map.width <= 0 || map.height <= 0 || !(map.resolution > 0.0) || !std::isfinite(map.resolution)) {
    error = "map: info.width = " + std::to_string(map.width) + ", height = " + std::to_string(map.height) +
            ", resolution = " + number(map.resolution) + ": expected a non-empty grid";
    return {};
  }
  const std::size_t n = static_cast<std::size_t>(map.width) * static_cast<std::size_t>(map.height);
  if (map.data.size() != n) {
    error = "map: data has " + std::to_string(map.data.size()) + " cells, width x height = " + std::to_string(n);
    return {};
  }
  // nav_msgs carries the resolution as a float32; map_server's is a decimal from its YAML (0.05),
  // which its float's 7 significant digits give back exactly.
  char text[32];
  std::snprintf(text, sizeof text, "%.7g", map.resolution);
  const double resolution = std::strtod(text, nullptr);
  OccupancyGrid grid(map.width, map.height, resolution, map.origin, Cell::unknown);
  for (int row = 0; row < map.height; ++row) {
    for (int col = 0; col < map.width; ++col) {
      const int v = map.data[grid.index(col, row)];
      if (v > 100 || v < -1) {
        error = "map: data[" + std::to_string(grid.index(col, row)) + "] = " + std::to_string(v) + ": expected -1..100";
        return {};
      }
      const double p = v / 100.0;
      if (v >= 0 && p > 0.65) {
        grid.set(col, row, Cell::occupied);
      } else if (v >= 0 && p < 0.196) {
        grid.set(col, row, Cell::free);
      }
    }
  }
  return grid;
}

// --- outputs ------------------------------------------------------------------------------------

StatusReport status_report(const StepOutput& out, ControlMode mode) {
  StatusReport r;
  if (!is_ok(out.status)) {
    r.level = 2;
  } else if (out.status == Status::limited || out.status == Status::searching_person) {
    r.level = 1;
  }
  r.message = describe(out.status);
  auto add = [&r](const char* key, std::string value) { r.values.emplace_back(key, std::move(value)); };
  add("status", to_string(out.status));
  add("status_code", std::to_string(static_cast<int>(out.status)));
  add("mode", to_string(mode));
  add("active_constraint", to_string(out.active_constraint));
  add("fallback", to_string(out.fallback));
  add("compliance", number(out.compliance));
  add("clearance_m", number(out.clearance_m));
  add("push_force_n", number(out.push_force_n));
  add("intent_confidence", number(out.intent_confidence));
  add("corridor_valid", out.corridor_valid ? "true" : "false");
  add("solver_evaluations", std::to_string(out.solver_evaluations));
  add("step_duration_s", number(out.step_duration_s));
  if (mode == ControlMode::follow) {
    add("followed_track_id", std::to_string(out.followed_person.track_id));
    add("followed_tracking", out.followed_person.tracking ? "true" : "false");
  }
  return r;
}

std::vector<Pose2> corridor_poses(const Corridor& corridor) {
  std::vector<Pose2> poses;
  poses.reserve(corridor.size);
  for (std::size_t i = 0; i < corridor.size && i < corridor.points.size(); ++i) poses.push_back(corridor.points[i].pose);
  return poses;
}

}  // namespace walkmate::naoqi
