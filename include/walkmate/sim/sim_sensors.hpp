#pragma once
// Pepper's base sensors simulated by ray-casting into the world truth at the layout's poses and
// rates: horizontal lasers (15 beams over 60 deg at 6.66 Hz each, phases staggered), sonars
// (nearest return in a 60 deg cone, sampled by 9 rays), infrared spots (a ray to their range),
// and bumpers (pressed by a contact at the shell near them). Range noise is Gaussian with the
// layout's standard deviation; the scenario's faults act on each source by name.
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "walkmate/core/sensor_data.hpp"
#include "walkmate/core/sensor_layout.hpp"
#include "walkmate/sim/faults.hpp"
#include "walkmate/sim/world.hpp"

namespace walkmate::sim {

struct SensorNoise {
  double heavy_noise_std_m = 0.4;   ///< `noise` fault: range noise (m)
  double ghost_probability = 0.6;   ///< `ghost` fault: chance that a reading is a spurious echo
  double ghost_min_m = 0.2;         ///< spurious echoes are uniform in [min, max] m
  double ghost_max_m = 1.2;
  int sonar_cone_rays = 9;
};

class SimSensors {
 public:
  SimSensors(SensorLayout layout, const FaultSchedule* faults, std::uint64_t seed, SensorNoise noise = {});

  /// Brings every source up to time t for the base at true pose map_T_base. contact_base: the
  /// point (base frame) where the shell touches something this cycle, if it does.
  void update(double t, const World& world, const Pose2& map_T_base, std::optional<Vec2> contact_base);

  const SensorFrame& frame() const noexcept { return frame_; }
  const SensorLayout& layout() const noexcept { return layout_; }

  /// One noiseless laser scan (for tests and pictures): ranges along the beams, max range when
  /// nothing is hit.
  static LaserFrame ideal_scan(const LaserSpec& spec, const World& world, const Pose2& map_T_base);

 private:
  float noisy_range(double truth, double max_range, double std_m, std::optional<FaultSpec::Kind> fault);

  SensorLayout layout_;
  const FaultSchedule* faults_;
  SensorNoise noise_;
  std::mt19937_64 rng_;
  SensorFrame frame_{};
  std::vector<double> next_laser_;
  std::vector<double> next_sonar_;
  bool primed_ = false;
};

}  // namespace walkmate::sim
