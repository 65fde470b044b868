// A downstream controller that only knows the installed package (find_package(walkmate), the
// public headers and libwalkmate.so): it loads a real building map, configures the shared
// controller, and runs the 50 Hz loop a robot runs (fill StepInput, call step(), read
// StepOutput), with its own ray-cast lasers standing in for the robot's. It then checks the
// step's contract: commands within the limits while the inputs are good, a safe stop with the
// status that says why when a laser frame is invalid or the lasers go silent.
#include <walkmate/controller/shared_controller.hpp>
#include <walkmate/map/occupancy_grid.hpp>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

namespace {

using namespace walkmate;

// Range along one beam in the prior map, marching at a quarter of a cell.
float cast_beam(const OccupancyGrid& map, Vec2 origin, double angle, double max_range) {
  const double step = 0.25 * map.resolution();
  const Vec2 dir{std::cos(angle), std::sin(angle)};
  for (double r = 0.0; r < max_range; r += step) {
    if (map.at_world(origin + r * dir) != Cell::free) return static_cast<float>(r);
  }
  return std::numeric_limits<float>::infinity();
}

void fill_lasers(const OccupancyGrid& map, const SensorLayout& layout, const Pose2& map_T_base,
                 double now, SensorFrame& frame) {
  for (std::size_t i = 0; i < layout.lasers.size(); ++i) {
    const LaserSpec& spec = layout.lasers[i];
    const Pose2 map_T_laser = map_T_base * spec.base_T_sensor;
    LaserFrame scan;
    scan.beam_count = spec.beam_count;
    for (int b = 0; b < spec.beam_count; ++b) {
      scan.ranges[static_cast<std::size_t>(b)] =
          cast_beam(map, map_T_laser.position(), map_T_laser.yaw + spec.beam_angle(b), spec.range_max_m);
    }
    frame.lasers[i] = stamped(now, scan);
  }
}

// Joint signals at rest, with the encoders' and current sensors' jitter of a real robot (a
// reading that repeats exactly for too long is taken for a frozen sensor).
JointSignals resting_joints(int k) {
  JointSignals joints;
  const double jitter = ((k * 7919) % 11 - 5) * 1e-4;
  for (auto& j : joints.joints) {
    j.sensed = jitter;
    j.current = 0.05 + 0.1 * std::fabs(jitter);
  }
  return joints;
}

int fail(const char* what) {
  std::fprintf(stderr, "consumer: %s\n", what);
  return 1;
}

}  // namespace

int main() {
  const std::string map_yaml = std::string(WALKMATE_MAPS_DIR) + "/aaf_care_home.yaml";
  auto map = std::make_shared<const OccupancyGrid>(load_map_server(map_yaml));

  SharedControllerConfig config;
  config.intent.supervision.start_locked = false;
  SharedController controller;
  controller.configure(config, map);
  controller.set_route({{-20.0, -70.2}});

  // The care home's long corridor (maps/scenarios/care_home_corridor_straight.yaml's start).
  Pose2 map_T_base{-30.0, -70.2, 0.0};
  StepInput in;
  StepOutput out;
  const double dt = 1.0 / 50.0;
  int stepped_ok = 0;
  for (int k = 0; k < 150; ++k) {
    in.now = k * dt;
    in.map_T_base = stamped(in.now, map_T_base);
    in.base_velocity = stamped(in.now, out.command);
    fill_lasers(*map, config.layout, map_T_base, in.now, in.sensors);
    for (auto& sonar : in.sensors.sonars) sonar = stamped(in.now, SonarReading{});
    in.sensors.contacts = stamped(in.now, ContactSensors{});
    in.joints = stamped(in.now, resting_joints(k));  // nobody pushes: the robot holds still
    const Status status = controller.step(in, out);
    if (!is_ok(status)) {
      std::fprintf(stderr, "consumer: step %d returned %s\n", k, to_string(status));
      return 1;
    }
    const double speed = std::hypot(out.command.vx, out.command.vy);
    if (!std::isfinite(speed) || speed > config.planner.limits.max_speed + 1e-9) return fail("command out of limits");
    map_T_base = map_T_base * Pose2{out.command.vx * dt, out.command.vy * dt, out.command.omega * dt};
    ++stepped_ok;
  }

  // A laser frame with NaN ranges: a safe stop that names the laser.
  in.now += dt;
  in.map_T_base = stamped(in.now, map_T_base);
  fill_lasers(*map, config.layout, map_T_base, in.now, in.sensors);
  in.sensors.lasers[0].value.ranges[3] = std::numeric_limits<float>::quiet_NaN();
  const Status invalid = controller.step(in, out);
  if (invalid != Status::input_invalid_laser) return fail("a NaN laser range was not reported as input_invalid_laser");

  // The lasers go silent while everything else stays fresh: a stop that says the laser is stale.
  Status stale = Status::ok;
  for (int k = 0; k < 100 && stale != Status::input_stale_laser; ++k) {
    in.now += dt;
    in.map_T_base = stamped(in.now, map_T_base);
    in.base_velocity = stamped(in.now, Twist2{});
    for (auto& sonar : in.sensors.sonars) sonar.stamp = in.now;
    in.sensors.contacts.stamp = in.now;
    in.joints = stamped(in.now, resting_joints(k));
    stale = controller.step(in, out);
  }
  if (stale != Status::input_stale_laser) return fail("silent lasers were not reported as input_stale_laser");
  if (std::hypot(out.command.vx, out.command.vy) > 1e-9) return fail("the robot still moves with no laser");

  std::printf("consumer: %d steps ok on %s, NaN laser -> %s, silent lasers -> %s\n", stepped_ok,
              map_yaml.c_str(), to_string(invalid), to_string(stale));
  return 0;
}
