#include "walkmate/core/sensor_layout.hpp"

#include <cmath>
#include <sstream>

#include "walkmate/core/sensor_data.hpp"

namespace walkmate {

SensorLayout pepper_sensor_layout() {
  SensorLayout l;
  // Horizontal "surrounding" lasers, projected frames of the URDF (docs/pepper-platform.md 3.2): the
  // emitters D/E/F are 0.034 m above the floor; NAOqi reports 15 segments per laser over 60 deg.
  const double side_yaw = 1.75728;  // +-100.7 deg
  l.lasers.push_back({"laser_front", Pose2{0.0562, 0.0, 0.0}, 0.034, 15, 60.0 * kPi / 180.0, 0.1, 3.0, 6.66, 0.02});
  l.lasers.push_back({"laser_left", Pose2{-0.018, 0.0899, side_yaw}, 0.034, 15, 60.0 * kPi / 180.0, 0.1, 3.0, 6.66, 0.02});
  l.lasers.push_back({"laser_right", Pose2{-0.018, -0.0899, -side_yaw}, 0.034, 15, 60.0 * kPi / 180.0, 0.1, 3.0, 6.66, 0.02});
  // Sonars (docs/pepper-platform.md 4.1): front 0.232 m, back 0.281 m above the floor, 60 deg cone,
  // operational range 0.15-2.5 m. The refresh rate is unconfirmed; 10 Hz as naoqi_driver polls.
  l.sonars.push_back({"sonar_front", Pose2{0.0699, 0.0, 0.0}, 0.232, 60.0 * kPi / 180.0, 0.15, 2.5, 10.0, 0.03});
  l.sonars.push_back({"sonar_back", Pose2{-0.0718, 0.0, kPi}, 0.281, 60.0 * kPi / 180.0, 0.15, 2.5, 10.0, 0.03});
  // Infrared spots: placement and range are UNCONFIRMED (docs/pepper-platform.md 4.2). Assumed at the
  // front corners of the shell, looking forward-outward, 0.5 m range.
  l.infrared.push_back({"infrared_left", Pose2{0.12, 0.10, 0.35}, 0.10, 0.5});
  l.infrared.push_back({"infrared_right", Pose2{0.12, -0.10, -0.35}, 0.10, 0.5});
  // Bumpers (docs/pepper-platform.md 4.3): URDF frames at the base corners, 0.07 m above the floor.
  l.bumpers.push_back({"bumper_front_left", Pose2{0.129, 0.227, 0.48886}, 0.07});
  l.bumpers.push_back({"bumper_front_right", Pose2{0.129, -0.227, -0.48886}, 0.07});
  l.bumpers.push_back({"bumper_back", Pose2{-0.251, 0.0, kPi}, 0.07});
  return l;
}

namespace {
std::string bad(const std::string& where, const char* field, double value, const char* rule) {
  std::ostringstream s;
  s << "sensors." << where << "." << field << " = " << value << ": " << rule;
  return s.str();
}
bool finite_pose(const Pose2& p) { return is_finite(p); }
}  // namespace

std::string check(const SensorLayout& layout) {
  if (layout.lasers.size() > static_cast<std::size_t>(kMaxLasers)) {
    return bad("lasers", "count", static_cast<double>(layout.lasers.size()), "at most 4 lasers");
  }
  if (layout.sonars.size() > static_cast<std::size_t>(kMaxSonars)) {
    return bad("sonars", "count", static_cast<double>(layout.sonars.size()), "at most 4 sonars");
  }
  if (layout.infrared.size() > static_cast<std::size_t>(kMaxInfrared)) {
    return bad("infrared", "count", static_cast<double>(layout.infrared.size()), "at most 4 infrared spots");
  }
  if (layout.bumpers.size() > static_cast<std::size_t>(kMaxBumpers)) {
    return bad("bumpers", "count", static_cast<double>(layout.bumpers.size()), "at most 4 bumpers");
  }
  for (std::size_t i = 0; i < layout.lasers.size(); ++i) {
    const LaserSpec& s = layout.lasers[i];
    const std::string w = "lasers[" + std::to_string(i) + "]";
    if (!finite_pose(s.base_T_sensor)) return bad(w, "pose", s.base_T_sensor.x, "must be finite");
    if (s.beam_count < 1 || s.beam_count > kMaxBeamsPerLaser) return bad(w, "beam_count", s.beam_count, "must be in [1, 64]");
    if (!(s.fov_rad > 0.0 && s.fov_rad <= 2.0 * kPi)) return bad(w, "fov", s.fov_rad, "must be in (0, 2 pi]");
    if (!(s.range_min_m >= 0.0 && s.range_min_m < s.range_max_m)) return bad(w, "range_min", s.range_min_m, "must be >= 0 and < range_max");
    if (!(s.range_max_m > 0.0 && s.range_max_m <= 30.0)) return bad(w, "range_max", s.range_max_m, "must be in (0, 30] m");
    if (!(s.rate_hz > 0.0 && s.rate_hz <= 1000.0)) return bad(w, "rate_hz", s.rate_hz, "must be in (0, 1000]");
    if (!(s.noise_std_m >= 0.0 && s.noise_std_m < 1.0)) return bad(w, "noise_std", s.noise_std_m, "must be in [0, 1) m");
    if (!std::isfinite(s.height_m)) return bad(w, "height", s.height_m, "must be finite");
  }
  for (std::size_t i = 0; i < layout.sonars.size(); ++i) {
    const SonarSpec& s = layout.sonars[i];
    const std::string w = "sonars[" + std::to_string(i) + "]";
    if (!finite_pose(s.base_T_sensor)) return bad(w, "pose", s.base_T_sensor.x, "must be finite");
    if (!(s.cone_rad > 0.0 && s.cone_rad < kPi)) return bad(w, "cone", s.cone_rad, "must be in (0, pi)");
    if (!(s.range_min_m >= 0.0 && s.range_min_m < s.range_max_m)) return bad(w, "range_min", s.range_min_m, "must be >= 0 and < range_max");
    if (!(s.range_max_m > 0.0 && s.range_max_m <= 30.0)) return bad(w, "range_max", s.range_max_m, "must be in (0, 30] m");
    if (!(s.rate_hz > 0.0 && s.rate_hz <= 1000.0)) return bad(w, "rate_hz", s.rate_hz, "must be in (0, 1000]");
  }
  for (std::size_t i = 0; i < layout.infrared.size(); ++i) {
    const InfraredSpec& s = layout.infrared[i];
    const std::string w = "infrared[" + std::to_string(i) + "]";
    if (!finite_pose(s.base_T_sensor)) return bad(w, "pose", s.base_T_sensor.x, "must be finite");
    if (!(s.range_m > 0.0 && s.range_m <= 5.0)) return bad(w, "range", s.range_m, "must be in (0, 5] m");
  }
  for (std::size_t i = 0; i < layout.bumpers.size(); ++i) {
    if (!finite_pose(layout.bumpers[i].base_T_sensor)) {
      return bad("bumpers[" + std::to_string(i) + "]", "pose", layout.bumpers[i].base_T_sensor.x, "must be finite");
    }
  }
  if (!(layout.band_min_z_m >= -1.0 && layout.band_min_z_m < layout.band_max_z_m && layout.band_max_z_m <= 3.0)) {
    return bad("band", "max_z", layout.band_max_z_m, "the height band needs -1 <= min_z < max_z <= 3 m");
  }
  return {};
}

}  // namespace walkmate
