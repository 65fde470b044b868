#pragma once
// A minimal closed loop for the shared controller's tests: Pepper's body model turns a push into
// joint signals, the controller steps at 50 Hz, and the base follows the command exactly (the
// full simulator with ray-cast sensors and simulated people lives in src/sim; here the obstacles
// are in the prior map, so the lasers report no returns).
#include <cmath>
#include <limits>
#include <memory>

#include "walkmate/body/body_model.hpp"
#include "walkmate/controller/shared_controller.hpp"

namespace walkmate::testing {

/// A corridor 2 m wide along +x from x = -2 to x = 20, walls beyond |y| > 1, and optionally a
/// wall across it at x = wall_x.
inline std::shared_ptr<OccupancyGrid> corridor_grid(double wall_x = 1e9) {
  auto g = std::make_shared<OccupancyGrid>(500, 100, 0.05, Pose2{-3.0, -2.5, 0.0}, Cell::free);
  for (int r = 0; r < g->height(); ++r) {
    for (int c = 0; c < g->width(); ++c) {
      const Vec2 p = g->cell_center(c, r);
      if (std::fabs(p.y) > 1.0 || p.x < -2.0 || p.x > 20.0 || (p.x > wall_x && p.x < wall_x + 0.2)) {
        g->set(c, r, Cell::occupied);
      }
    }
  }
  return g;
}

struct Loop {
  SharedController controller;
  body::BodyModel body;
  StepInput in;
  StepOutput out;
  Pose2 pose{0.0, 0.0, 0.0};
  Twist2 velocity;
  double now = 0.0;
  bool lasers_fresh = true;

  // Named defaults: GCC 12 warns (maybe-uninitialized, a false positive) on brace temporaries.
  static const SharedControllerConfig& defaults() {
    static const SharedControllerConfig c;
    return c;
  }
  Loop() : Loop(defaults(), corridor_grid()) {}
  Loop(const SharedControllerConfig& config, const std::shared_ptr<OccupancyGrid>& grid) {
    SharedControllerConfig c = config;
    c.use_planner = false;  // the tests of the step itself; the planner has its own
    controller.configure(c, grid);
    body.reset(1);
    body.settle(2.0);
    // Calibration of the holding torque: one second nobody touches the robot.
    for (int i = 0; i < 60; ++i) step(body::Push{});
    controller.set_locked(false);
  }

  void fill_inputs() {
    in.now = now;
    in.map_T_base = stamped(now, pose);
    in.base_velocity = stamped(now, velocity);
    in.joints = stamped(now, body.signals());
    ContactSensors contacts;
    in.sensors.contacts = stamped(now, contacts);
    for (int l = 0; l < 3; ++l) {
      LaserFrame f;
      f.beam_count = 15;
      f.ranges.fill(std::numeric_limits<float>::infinity());
      if (lasers_fresh) in.sensors.lasers[static_cast<std::size_t>(l)] = stamped(now, f);
    }
    for (int s = 0; s < 2; ++s) in.sensors.sonars[static_cast<std::size_t>(s)] = stamped(now, SonarReading{});
  }

  Status step(const body::Push& push) {
    body.step(0.02, push);
    fill_inputs();
    const Status s = controller.step(in, out);
    velocity = out.command;
    pose = integrate(pose, velocity, 0.02);
    now += 0.02;
    return s;
  }
};

inline body::Push forward_push(double newtons) {
  body::Push p;
  p.contact = ContactPoint::back;
  p.force = Vec2{newtons, 0.0};
  return p;
}

}  // namespace walkmate::testing
