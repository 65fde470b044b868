// The node's conversions without ROS (walkmate_ros_adapter): what naoqi_driver publishes, as
// plain structs, turned into one StepInput and stepped, and the step's output turned back into
// what the node publishes. A ROS 2 node (docs/ros2.md) is these calls plus field copies.
//
//   walkmate_example_naoqi_conversions
// Checks the round trips the node and the bag writer rely on (naoqi_driver's merged laser scan
// to within a float's last bit, per-laser scans, sonars, infrared, joints, temperatures, touch
// events, the map exactly) and exits 0 when they hold, 1 otherwise.
#include <cmath>
#include <cstdio>
#include <string>

#include "walkmate/controller/shared_controller.hpp"
#include "walkmate_ros/input_assembler.hpp"
#include "walkmate_ros/naoqi_adapter.hpp"

using namespace walkmate;

namespace {
int failures = 0;
void check(bool ok, const std::string& what) {
  if (!ok) {
    std::printf("FAIL: %s\n", what.c_str());
    ++failures;
  }
}
}  // namespace

int main() {
  const SensorLayout layout = pepper_sensor_layout();

  // naoqi_driver's merged scan: ranges from base_footprint, back to each laser's own ranges.
  std::array<LaserFrame, kMaxLasers> frames{};
  for (std::size_t l = 0; l < layout.lasers.size(); ++l) {
    frames[l].beam_count = layout.lasers[l].beam_count;
    for (int i = 0; i < frames[l].beam_count; ++i) frames[l].ranges[static_cast<std::size_t>(i)] = 0.4f + 0.173f * static_cast<float>(i + l);
  }
  frames[0].ranges[3] = std::numeric_limits<float>::infinity();  // no return
  const naoqi::LaserScanData merged = naoqi::naoqi_scan_from_lasers(frames, layout, 1.0);
  std::array<LaserFrame, kMaxLasers> back{};
  std::array<bool, kMaxLasers> filled{};
  check(naoqi::lasers_from_naoqi_scan(merged, layout, back, filled).empty(), "merged scan rejected");
  for (std::size_t l = 0; l < layout.lasers.size(); ++l) {
    check(filled[l], layout.lasers[l].name + " not in the merged scan");
    for (int i = 0; i < frames[l].beam_count; ++i) {
      const auto k = static_cast<std::size_t>(i);
      // Exact, or one float apart where no float distance converts back exactly.
      const float a = frames[l].ranges[k], b = back[l].ranges[k];
      check(a == b || (std::isinf(a) && std::isinf(b)) || std::nextafter(a, b) == b,
            layout.lasers[l].name + " beam " + std::to_string(i) + ": " + std::to_string(frames[l].ranges[k]) + " came back as " +
                std::to_string(back[l].ranges[k]));
    }
  }
  std::printf("merged scan: %zu ranges, right laser beam 0 at %.3f m from the laser = %.3f m from base_footprint\n",
              merged.ranges.size(), static_cast<double>(frames[2].ranges[0]), static_cast<double>(merged.ranges[0]));
  naoqi::LaserScanData wrong = merged;
  wrong.ranges.pop_back();
  check(!naoqi::lasers_from_naoqi_scan(wrong, layout, back, filled).empty(), "a 60-beam scan was accepted");

  // One cycle of inputs, as the node queues them, assembled for the step.
  naoqi::InputAssembler inputs(layout);
  const double t = 2.0;
  for (std::size_t l = 0; l < layout.lasers.size(); ++l) {
    check(inputs.add_laser_scan(static_cast<int>(l), naoqi::scan_from_laser(frames[l], layout.lasers[l], t)).empty(), "laser scan");
  }
  for (std::size_t s = 0; s < layout.sonars.size(); ++s) {
    check(inputs.add_sonar(static_cast<int>(s), naoqi::range_from_sonar(SonarReading{1.25f}, layout.sonars[s], t)).empty(), "sonar");
  }
  check(inputs.add_infrared(0, naoqi::range_from_infrared(true, layout.infrared[0], t)).empty(), "infrared");
  JointSignals js;
  for (int j = 0; j < kJointCount; ++j) {
    JointState& s = js.joints[static_cast<std::size_t>(j)];
    s.commanded = 0.1 * j;
    s.sensed = 0.1 * j + 0.01;
    s.current = 0.3 + j;
    s.temperature = 41.5 + j;
    s.temperature_status = j == 0 ? 1 : 0;
  }
  check(inputs.add_joint_states(naoqi::joint_states_from(js, t)).empty(), "joint_states");
  check(inputs.add_joint_commands(naoqi::joint_commands_from(js, t)).empty(), "joint_commands");
  check(inputs.add_joint_diagnostics(t, naoqi::joint_diagnostics_from(js)).empty(), "diagnostics");
  check(inputs.add_odometry({t, Pose2{-30.0, -70.2, 0.3}, Twist2{0.1, 0.0, 0.05}}).empty(), "odom");
  check(inputs.add_touch(t, {naoqi::TouchKind::bumper, 2, true}).empty(), "bumper back");
  check(!inputs.add_touch(t, {naoqi::TouchKind::head, 7, true}).empty(), "head button 7 was accepted");
  check(inputs.missing(t).empty(), "missing: " + inputs.missing(t));
  check(!inputs.missing(t - 0.1).empty(), "sources reported heard before their first stamp");

  StepInput in;
  inputs.assemble(t, Pose2{}, true, in);
  check(in.now == t && in.joints.stamp == t && in.map_T_base.stamp == t, "stamps");
  check(in.map_T_base.value.yaw == 0.3 && in.base_velocity.value.omega == 0.05, "odometry");
  for (int j = 0; j < kJointCount; ++j) {
    const JointState& a = js.joints[static_cast<std::size_t>(j)];
    const JointState& b = in.joints.value.joints[static_cast<std::size_t>(j)];
    check(a.commanded == b.commanded && a.sensed == b.sensed && a.current == b.current && a.temperature == b.temperature &&
              a.temperature_status == b.temperature_status,
          std::string("joint ") + naoqi::pepper_joint_names()[static_cast<std::size_t>(j)]);
  }
  check(in.sensors.contacts.value.bumpers[2] && !in.sensors.contacts.value.bumpers[0], "bumper back pressed");
  check(in.sensors.contacts.value.infrared[0], "infrared left");
  check(in.sensors.sonars[0].value.range == 1.25f, "sonar range");

  // The map as /map carries it (float32 resolution), back to the step's prior map.
  naoqi::MapData m;
  m.resolution = static_cast<double>(0.05f);
  m.width = 3;
  m.height = 2;
  m.origin = Pose2{-1.0, -2.0, 0.0};
  m.data = {0, 100, -1, 50, 10, 70};
  std::string error;
  const OccupancyGrid grid = naoqi::grid_from_map(m, error);
  check(error.empty(), "map: " + error);
  check(grid.resolution() == 0.05, "map resolution " + std::to_string(grid.resolution()));
  check(grid.at(0, 0) == Cell::free && grid.at(1, 0) == Cell::occupied && grid.at(2, 0) == Cell::unknown &&
            grid.at(0, 1) == Cell::unknown && grid.at(1, 1) == Cell::free && grid.at(2, 1) == Cell::occupied,
        "map cells");
  m.data[4] = 101;
  naoqi::grid_from_map(m, error);
  check(!error.empty(), "a cell of 101 was accepted");

  // The step on that input (no map: live sensing only), and what the node publishes of it.
  SharedControllerConfig config;
  config.use_planner = false;
  SharedController controller;
  controller.configure(config, nullptr);
  StepOutput out;
  controller.step(in, out);
  const naoqi::StatusReport report = naoqi::status_report(out, config.mode);
  std::printf("step: %s, level %d: %s\n", to_string(out.status), report.level, report.message.c_str());
  check(out.status == Status::bumper_latched && report.level == 2, "a pressed bumper must latch the stop");
  check(out.command.is_zero(), "the command must be a stop from rest");

  std::printf("%s\n", failures == 0 ? "all conversions exact" : "conversions FAILED");
  return failures == 0 ? 0 : 1;
}
