#include "walkmate/sim/sim_sensors.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace walkmate::sim {

SimSensors::SimSensors(SensorLayout layout, const FaultSchedule* faults, std::uint64_t seed, SensorNoise noise)
    : layout_(std::move(layout)), faults_(faults), noise_(noise), rng_(seed) {
  // Stagger the lasers over one period, as Pepper's three cameras are not triggered together.
  for (std::size_t i = 0; i < layout_.lasers.size(); ++i) {
    next_laser_.push_back(static_cast<double>(i) / (static_cast<double>(layout_.lasers.size()) * layout_.lasers[i].rate_hz));
  }
  for (std::size_t i = 0; i < layout_.sonars.size(); ++i) next_sonar_.push_back(0.5 * static_cast<double>(i) / layout_.sonars[i].rate_hz);
}

float SimSensors::noisy_range(double truth, double max_range, double std_m, std::optional<FaultSpec::Kind> fault) {
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  if (fault == FaultSpec::Kind::ghost && u(rng_) < noise_.ghost_probability) {
    return static_cast<float>(noise_.ghost_min_m + (noise_.ghost_max_m - noise_.ghost_min_m) * u(rng_));
  }
  if (truth >= max_range) return std::numeric_limits<float>::infinity();  // no return
  const double s = fault == FaultSpec::Kind::noise ? noise_.heavy_noise_std_m : std_m;
  const double r = std::max(0.0, truth + s * n(rng_));
  return static_cast<float>(r);
}

LaserFrame SimSensors::ideal_scan(const LaserSpec& spec, const World& world, const Pose2& map_T_base) {
  LaserFrame f;
  f.beam_count = spec.beam_count;
  const Pose2 map_T_sensor = map_T_base * spec.base_T_sensor;
  for (int b = 0; b < spec.beam_count; ++b) {
    const double r = world.raycast(map_T_sensor.position(), map_T_sensor.yaw + spec.beam_angle(b), spec.range_max_m);
    f.ranges[static_cast<std::size_t>(b)] = static_cast<float>(r);
  }
  return f;
}

void SimSensors::update(double t, const World& world, const Pose2& map_T_base, std::optional<Vec2> contact_base) {
  auto fault_of = [&](const std::string& name) {
    return faults_ ? faults_->active(name, t) : std::optional<FaultSpec::Kind>{};
  };
  // The sensors were running before the run starts: every source has a frame at the first update.
  const bool first = !primed_;
  primed_ = true;
  for (std::size_t i = 0; i < layout_.lasers.size(); ++i) {
    if (!first && t + 1e-9 < next_laser_[i]) continue;
    const LaserSpec& spec = layout_.lasers[i];
    if (t + 1e-9 >= next_laser_[i]) next_laser_[i] += 1.0 / spec.rate_hz;  // (a primed frame keeps the phase)
    const auto fault = fault_of(spec.name);
    LaserFrame f = ideal_scan(spec, world, map_T_base);
    for (int b = 0; b < f.beam_count; ++b) {
      float& r = f.ranges[static_cast<std::size_t>(b)];
      r = noisy_range(r, spec.range_max_m, spec.noise_std_m, fault);
    }
    publish(frame_.lasers[i], t, f, fault);
  }
  for (std::size_t i = 0; i < layout_.sonars.size(); ++i) {
    if (!first && t + 1e-9 < next_sonar_[i]) continue;
    const SonarSpec& spec = layout_.sonars[i];
    if (t + 1e-9 >= next_sonar_[i]) next_sonar_[i] += 1.0 / spec.rate_hz;
    const auto fault = fault_of(spec.name);
    // The first echo in the cone is the nearest surface any of its rays meets.
    const Pose2 map_T_sensor = map_T_base * spec.base_T_sensor;
    double nearest = spec.range_max_m;
    const int n = std::max(1, noise_.sonar_cone_rays);
    for (int k = 0; k < n; ++k) {
      const double a = n == 1 ? 0.0 : -0.5 * spec.cone_rad + spec.cone_rad * k / (n - 1);
      nearest = std::min(nearest, world.raycast(map_T_sensor.position(), map_T_sensor.yaw + a, spec.range_max_m));
    }
    SonarReading s;
    s.range = noisy_range(nearest, spec.range_max_m, spec.noise_std_m, fault);
    if (static_cast<double>(s.range) < spec.range_min_m) s.range = static_cast<float>(spec.range_min_m);  // too close reads as minimum
    publish(frame_.sonars[i], t, s, fault);
  }
  // Contacts (bumpers, infrared, touch) are sampled every cycle.
  ContactSensors c = frame_.contacts.value;
  for (std::size_t i = 0; i < layout_.infrared.size(); ++i) {
    const InfraredSpec& spec = layout_.infrared[i];
    const Pose2 map_T_sensor = map_T_base * spec.base_T_sensor;
    bool hit = world.raycast(map_T_sensor.position(), map_T_sensor.yaw, spec.range_m) < spec.range_m;
    const auto fault = fault_of(spec.name);
    if (fault == FaultSpec::Kind::ghost || fault == FaultSpec::Kind::noise) {
      std::uniform_real_distribution<double> u(0.0, 1.0);
      if (u(rng_) < noise_.ghost_probability) hit = !hit;
    }
    if (fault != FaultSpec::Kind::dropout && fault != FaultSpec::Kind::freeze) c.infrared[i] = hit;
  }
  const auto bumper_fault = fault_of("bumpers");
  if (bumper_fault != FaultSpec::Kind::dropout && bumper_fault != FaultSpec::Kind::freeze) {
    // The bumper nearest the contact point is the one pressed.
    for (std::size_t i = 0; i < layout_.bumpers.size(); ++i) c.bumpers[i] = false;
    if (contact_base && !layout_.bumpers.empty()) {
      std::size_t best = 0;
      double best_d = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < layout_.bumpers.size(); ++i) {
        const double d = norm(layout_.bumpers[i].base_T_sensor.position() - *contact_base);
        if (d < best_d) {
          best_d = d;
          best = i;
        }
      }
      c.bumpers[best] = true;
    }
    if (bumper_fault == FaultSpec::Kind::ghost) c.bumpers[0] = true;
  }
  publish(frame_.contacts, t, c, fault_of("touch"));
}

}  // namespace walkmate::sim
