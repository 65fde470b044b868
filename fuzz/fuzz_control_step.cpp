// The 50 Hz shared-control step (SharedController::step) over fuzzed episodes: a fresh
// controller per input (so every finding replays), a settled and calibrated body, then up to
// kMaxSteps cycles whose pushes, joint signals, sensor readings, poses, velocities, stamps and
// clock come from the bytes, each of them possibly hostile. After every cycle the command must
// be finite and within the speed, yaw-rate and acceleration limits of the configuration; a
// violation traps. The planner thread is off (use_planner = false): libFuzzer needs every run
// of an input to behave the same, and the planner's threading has its own TSan tests.
#include <cmath>
#include <cstddef>
#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>

#include "step_decoder.hpp"
#include "walkmate/body/body_model.hpp"
#include "walkmate/controller/shared_controller.hpp"

namespace {
using namespace walkmate;

constexpr int kMaxSteps = 150;
constexpr double kTol = 1e-9;

// A corridor 2 m wide along +x with a wall across it at x = 4: obstacles are near, the
// compliance law and the clearance constraints are active in most episodes.
std::shared_ptr<const OccupancyGrid> corridor_map() {
  static const std::shared_ptr<const OccupancyGrid> map = [] {
    auto g = std::make_shared<OccupancyGrid>(160, 60, 0.05, Pose2{-2.0, -1.5, 0.0}, Cell::free);
    for (int r = 0; r < g->height(); ++r) {
      for (int c = 0; c < g->width(); ++c) {
        const Vec2 p = g->cell_center(c, r);
        if (std::fabs(p.y) > 1.0 || p.x < -1.5 || (p.x > 4.0 && p.x < 4.2)) g->set(c, r, Cell::occupied);
      }
    }
    return g;
  }();
  return map;
}

void corrupt_joint(fuzz::ByteReader& in, JointSignals& j) {
  JointState& s = j.joints[in.u8() % kJointCount];
  switch (in.u8() % 5) {
    case 0: s.commanded = in.any(-3.0, 3.0); break;
    case 1: s.sensed = in.any(-3.0, 3.0); break;
    case 2: s.current = in.any(-1.0, 5.0); break;
    case 3: s.temperature = in.any(-20.0, 120.0); break;
    default: s.temperature_status = static_cast<int>(in.u8()) - 64; break;
  }
}

void fuzz_lasers(fuzz::ByteReader& in, SensorFrame& f) {
  Stamped<LaserFrame>& l = f.lasers[in.u8() % kMaxLasers];
  const std::uint8_t count = in.u8();
  l.value.beam_count = count < 200 ? 15 : static_cast<int>(count) - 200;  // mostly Pepper's 15
  for (int k = in.u8() % 16; k > 0; --k) {
    l.value.ranges[in.u8() % kMaxBeamsPerLaser] = static_cast<float>(in.any(0.0, 6.0));
  }
}

// The clock the step is told: mostly the true one, sometimes what a broken clock reports. The
// true clock keeps running, so one bad cycle does not poison the rest of the episode.
double reported_clock(fuzz::ByteReader& in, double clock) {
  const std::uint8_t t = in.u8();
  if (t < 224) return clock;
  switch (t % 8) {
    case 0: return clock - 0.02;        // the previous cycle's time again
    case 1: return clock - 0.07;        // clock backwards
    case 2: return clock + 0.3;         // a jump ahead
    case 3: return clock + 5.0;         // a long pause
    case 4: return std::numeric_limits<double>::quiet_NaN();
    case 5: return std::numeric_limits<double>::infinity();
    case 6: return clock + 1e-7;
    default: return in.any(-1e3, 1e3);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::ByteReader in(data, size);
  SharedControllerConfig config;
  config.mode = static_cast<ControlMode>(in.u8() % 3);
  config.use_planner = false;
  // A 3 m clearance window instead of 6 m: a quarter of the cells to roll and rebuild per step
  // under ASan (the episodes stay inside the corridor's 2 m), so libFuzzer runs several times
  // as many episodes in the CI stage's 20 s.
  config.clearance.size_m = 3.0;
  config.clearance.query_range_m = 1.0;
  config.clearance.field_max_distance_m = 1.5;
  SharedController controller;
  controller.configure(config, corridor_map());
  const MotionLimits lim = controller.config().planner.limits;
  const double dt = 1.0 / controller.config().planner.control.rate_hz;

  body::BodyModel body;
  body.reset(in.u8());
  body.settle(2.0);
  StepInput si;
  StepOutput out;
  Pose2 pose{0.0, 0.0, 0.0};
  Twist2 velocity, last;
  double clock = 0.0, now = 0.0;
  auto fresh_inputs = [&] {
    si.now = now;
    si.map_T_base = stamped(now, pose);
    si.base_velocity = stamped(now, velocity);
    si.joints = stamped(now, body.signals());
    si.sensors.contacts = stamped(now, ContactSensors{});
    for (int l = 0; l < 3; ++l) {
      LaserFrame f;
      f.beam_count = 15;
      f.ranges.fill(std::numeric_limits<float>::infinity());
      si.sensors.lasers[static_cast<std::size_t>(l)] = stamped(now, f);
    }
    for (int s = 0; s < 2; ++s) si.sensors.sonars[static_cast<std::size_t>(s)] = stamped(now, SonarReading{});
  };
  // The acceleration limits hold per elapsed time: the safety layer takes the time since the
  // newest valid clock reading, at most max_dt_s, and the nominal cycle when the clock is invalid
  // (SafetyMonitor::assess). Mirrored here, so a clock jump is not mistaken for a violation.
  const double max_dt = controller.config().safety.max_dt_s;
  double clock_seen = 0.0;
  bool have_clock = false;
  auto elapsed = [&](double reported) {
    if (!std::isfinite(reported) || (have_clock && reported <= clock_seen)) return dt;
    const double e = have_clock ? std::min(reported - clock_seen, max_dt) : dt;
    clock_seen = reported;
    have_clock = true;
    return e;
  };
  auto check_step = [&] {
    const Twist2 c = out.command;
    const double step_dt = elapsed(si.now);
    if (!is_finite(c)) __builtin_trap();
    if (c.speed() > lim.max_speed + kTol || std::fabs(c.omega) > lim.max_omega + kTol) __builtin_trap();
    if (norm(c.linear() - last.linear()) > lim.max_accel * step_dt + kTol) __builtin_trap();
    if (std::fabs(c.omega - last.omega) > lim.max_alpha * step_dt + kTol) __builtin_trap();
    if (std::isnan(out.compliance) || out.compliance < 0.0 || out.compliance > 1.0) __builtin_trap();
    if (std::isnan(out.clearance_m) || !is_finite(out.intent) || std::isnan(out.push_force_n)) __builtin_trap();
    last = c;
  };

  // Calibration: one second nobody touches the robot, then the therapist unlocks.
  for (int i = 0; i < 50; ++i) {
    body.step(dt, body::Push{});
    fresh_inputs();
    controller.step(si, out);
    check_step();
    now = clock += dt;
  }
  controller.set_locked(false);

  for (int step = 0; step < kMaxSteps && !in.empty(); ++step) {
    const std::uint8_t mask = in.u8();
    body::Push push;
    push.contact = static_cast<ContactPoint>(in.u8() % kContactPointCount);
    push.force = Vec2{in.in(-60.0, 60.0), in.in(-40.0, 40.0)};
    push.lean_load = in.in(0.0, 200.0);
    push.lateral_offset = in.in(-0.2, 0.2);
    body.step(dt, push);
    clock += dt;
    now = reported_clock(in, clock);
    fresh_inputs();
    if (mask & 0x01) corrupt_joint(in, si.joints.value);
    if (mask & 0x02) fuzz_lasers(in, si.sensors);
    if (mask & 0x04) si.sensors.sonars[in.u8() % kMaxSonars].value.range = static_cast<float>(in.any(0.0, 5.0));
    if (mask & 0x08) {
      const std::uint8_t bits = in.u8();
      for (int b = 0; b < kMaxBumpers; ++b) si.sensors.contacts.value.bumpers[b] = (bits >> b & 1U) != 0;
      for (int b = 0; b < kMaxInfrared; ++b) si.sensors.contacts.value.infrared[b] = (bits >> (4 + b) & 1U) != 0;
      si.sensors.contacts.value.head_front = in.flag();
    }
    if (mask & 0x10) {  // a source's stamp: stale, from the future, never received or not finite
      const double s = in.any(now - 2.0, now + 0.5);
      switch (in.u8() % 6) {
        case 0: si.map_T_base.stamp = s; break;
        case 1: si.base_velocity.stamp = s; break;
        case 2: si.joints.stamp = s; break;
        case 3: si.sensors.lasers[in.u8() % kMaxLasers].stamp = s; break;
        case 4: si.sensors.sonars[in.u8() % kMaxSonars].stamp = s; break;
        default: si.sensors.contacts.stamp = s; break;
      }
    }
    if (mask & 0x20) si.map_T_base.value = Pose2{in.any(-3.0, 6.0), in.any(-1.5, 1.5), in.any(-4.0, 4.0)};
    if (mask & 0x40) si.base_velocity.value = Twist2{in.any(-1.0, 1.0), in.any(-1.0, 1.0), in.raw_double()};
    if (mask & 0x80) {  // the therapist's controls and an external tracker's person
      switch (in.u8() % 4) {
        case 0: controller.set_locked(in.flag()); break;
        case 1: controller.reset_bumper_latch(); break;
        case 2: controller.designate_person(static_cast<int>(in.u8()) - 8, now); break;
        default: break;
      }
      si.person = stamped(in.any(now - 1.0, now), PersonObservation{Vec2{in.any(-3.0, 3.0), in.any(-2.0, 2.0)},
                                                                     Vec2{in.any(-2.0, 2.0), in.any(-2.0, 2.0)},
                                                                     in.any(0.0, 1.0)});
    }
    controller.step(si, out);
    check_step();
    velocity = out.command;
    pose = integrate(pose, velocity, dt);
  }
  return 0;
}
