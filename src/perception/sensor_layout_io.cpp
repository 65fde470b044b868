#include "walkmate/perception/sensor_layout_io.hpp"

#include "core/yaml_fields.hpp"
#include "walkmate/core/sensor_data.hpp"

namespace walkmate {

namespace {

Pose2 read_pose(const yaml::Fields& f) {
  const yaml::Fields p = f.map("pose");
  Pose2 pose{p.number_in("x", -5.0, 5.0), p.number_in("y", -5.0, 5.0), p.number_in("yaw", 0.0, -2.0 * kPi, 2.0 * kPi)};
  p.finish();
  return pose;
}

// Every sensor has a name, a pose on the base and a height; the ranging ones (lasers, sonars)
// also share their range, rate and noise fields. Read in this order, so messages stay stable.
template <class Spec>
void read_placement(const yaml::Fields& f, Spec& s) {
  s.name = f.text("name");
  s.base_T_sensor = read_pose(f);
  s.height_m = f.number_in("height", s.height_m, -1.0, 3.0);
}

template <class Spec>
void read_ranging(const yaml::Fields& f, Spec& s) {
  s.range_min_m = f.number_in("range_min", s.range_min_m, 0.0, 30.0);
  s.range_max_m = f.number_in("range_max", s.range_max_m, 1e-6, 30.0);
  s.rate_hz = f.number_in("rate_hz", s.rate_hz, 1e-6, 1000.0);
  s.noise_std_m = f.number_in("noise_std", s.noise_std_m, 0.0, 1.0);
}

LaserSpec read_laser(const yaml::Fields& f) {
  LaserSpec s;
  read_placement(f, s);
  s.beam_count = static_cast<int>(f.integer_in("beam_count", s.beam_count, 1, kMaxBeamsPerLaser));
  s.fov_rad = f.number_in("fov", s.fov_rad, 1e-6, 2.0 * kPi);
  read_ranging(f, s);
  f.finish();
  return s;
}

SonarSpec read_sonar(const yaml::Fields& f) {
  SonarSpec s;
  read_placement(f, s);
  s.cone_rad = f.number_in("cone", s.cone_rad, 1e-6, kPi);
  read_ranging(f, s);
  f.finish();
  return s;
}

InfraredSpec read_infrared(const yaml::Fields& f) {
  InfraredSpec s;
  read_placement(f, s);
  s.range_m = f.number_in("range", s.range_m, 1e-6, 5.0);
  f.finish();
  return s;
}

BumperSpec read_bumper(const yaml::Fields& f) {
  BumperSpec s;
  read_placement(f, s);
  f.finish();
  return s;
}

}  // namespace

SensorLayout load_sensor_layout(const std::string& yaml_path) {
  const yaml::Fields top(yaml::load_file(yaml_path), yaml_path);
  SensorLayout l;
  if (const auto band = top.optional_map("band")) {
    l.band_min_z_m = band->number_in("min_z", l.band_min_z_m, -1.0, 3.0);
    l.band_max_z_m = band->number_in("max_z", l.band_max_z_m, -1.0, 3.0);
    band->finish();
  }
  for (const yaml::Fields& f : top.maps("lasers")) l.lasers.push_back(read_laser(f));
  for (const yaml::Fields& f : top.maps("sonars")) l.sonars.push_back(read_sonar(f));
  for (const yaml::Fields& f : top.maps("infrared")) l.infrared.push_back(read_infrared(f));
  for (const yaml::Fields& f : top.maps("bumpers")) l.bumpers.push_back(read_bumper(f));
  top.finish();
  // Cross-field rules (counts against the step's capacity, range_min < range_max, band order).
  const std::string problem = check(l);
  if (!problem.empty()) throw InputError(yaml_path, "", "", problem);
  return l;
}

}  // namespace walkmate
