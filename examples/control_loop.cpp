// A control loop around walkmate::walkmate, as a robot's controller would write it: configure
// the shared controller on a real map, then every 20 ms fill StepInput, call step() and send
// StepOutput::command to the base. Here the robot is a stand-in made of the library's own
// parts: the body model turns a person's push into joint signals (the only way the push reaches
// the controller), the simulator's sensors ray-cast Pepper's lasers and sonars into the map, and
// the base executes the command exactly. On Pepper these come from naoqi_driver (ros/).
//
//   walkmate_example_control_loop MAP_YAML
// Walks 3 m down the care home's corridor with a steady 12 N push; exits 0 when the robot moved
// forward under the push without leaving the corridor, 1 otherwise.
#include <cmath>
#include <cstdio>
#include <memory>

#include "walkmate/body/body_model.hpp"
#include "walkmate/controller/shared_controller.hpp"
#include "walkmate/map/occupancy_grid.hpp"
#include "walkmate/sim/sim_sensors.hpp"
#include "walkmate/sim/world.hpp"

using namespace walkmate;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s MAP_YAML\n", argv[0]);
    return 2;
  }
  try {
    auto map = std::make_shared<const OccupancyGrid>(load_map_server(argv[1]));

    // --- set-up (may allocate and throw) -------------------------------------------------------
    SharedControllerConfig config;
    config.mode = ControlMode::assisted;
    config.intent.supervision.start_locked = false;  // the therapist has unlocked motion
    SharedController controller;
    controller.configure(config, map);
    const Pose2 start{-30.0, -70.2, 0.0};             // the care home's straight corridor
    controller.set_route({start.position(), {-27.0, -70.2}});

    // --- the stand-in robot --------------------------------------------------------------------
    const sim::World world(*map, {});
    sim::SimSensors sensors(config.layout, nullptr, 7);
    body::BodyModel body(body::BodyModelConfig{});
    body.settle(1.0);

    // --- the 50 Hz loop ------------------------------------------------------------------------
    const double dt = 1.0 / config.planner.control.rate_hz;
    Pose2 pose = start;
    Twist2 velocity;
    StepInput in;
    StepOutput out;
    int ok_cycles = 0;
    double min_clearance = 1e9;
    for (int k = 0; k < 20 * 50; ++k) {
      const double t = k * dt;
      // Nobody touches the robot during the controller's 1 s no-touch calibration.
      if (t < 1.5) {
        body.step(dt);
      } else {
        body::Push push;
        push.force = {12.0, 0.0};
        body.step(dt, push);
      }
      sensors.update(t, world, pose, std::nullopt);

      in.now = t;                                       // the controller's clock
      in.map_T_base = Stamped<Pose2>{t, pose};          // localisation
      in.base_velocity = Stamped<Twist2>{t, velocity};  // odometry
      in.sensors = sensors.frame();                     // lasers, sonars, bumpers, infrared
      in.joints = Stamped<JointSignals>{t, body.signals()};
      controller.step(in, out);                         // never throws, never blocks

      velocity = out.command;                           // the base executes the command
      pose = integrate(pose, velocity, dt);
      if (is_ok(out.status)) ++ok_cycles;
      if (out.clearance_m > 0.0) min_clearance = std::fmin(min_clearance, out.clearance_m);
      if (k % 100 == 0) {
        std::printf("t = %5.2f s  x = %7.3f  y = %7.3f  v = %.3f m/s  R_c = %.2f  push = %5.1f N  %s (%s)\n", t, pose.x,
                    pose.y, velocity.speed(), out.compliance, out.push_force_n, to_string(out.status),
                    to_string(out.active_constraint));
      }
      if (pose.x >= -27.0) break;
    }
    const double walked = pose.x - start.x;
    std::printf("walked %.2f m, %d cycles in normal operation, closest obstacle %.2f m\n", walked, ok_cycles, min_clearance);
    const bool moved = walked > 1.0;
    const bool in_corridor = std::fabs(pose.y - start.y) < 0.5 && min_clearance > config.planner.control.stop_distance_m;
    return moved && in_corridor ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
