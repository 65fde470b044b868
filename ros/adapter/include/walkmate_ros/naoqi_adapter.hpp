#pragma once
// Conversions between the topics Pepper's ROS driver (naoqi_driver) publishes and the control
// step's StepInput / StepOutput, without ROS: the messages are mirrored by plain structs with
// the same fields, so that the ROS 1 node (ros/node) and a ROS 2 node (docs/ros2.md) are thin
// layers that copy fields and call these functions. Every function that reads a message returns
// an empty string when it used it, else one sentence naming the topic's field and value.
//
// Frames: REP-103 / REP-105 (map, odom, base_footprint). Times: seconds on the step's clock
// (StepClock turns ROS stamps into it).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "walkmate/control/step_io.hpp"
#include "walkmate/controller/shared_controller.hpp"
#include "walkmate/core/sensor_layout.hpp"
#include "walkmate/map/occupancy_grid.hpp"
#include "walkmate/planning/corridor.hpp"

namespace walkmate::naoqi {

// --- plain mirrors of the messages ------------------------------------------------------------

/// sensor_msgs/LaserScan.
struct LaserScanData {
  double stamp = 0.0;
  std::string frame_id;
  float angle_min = 0.0f, angle_max = 0.0f, angle_increment = 0.0f;
  float range_min = 0.0f, range_max = 0.0f;
  std::vector<float> ranges;
};

/// sensor_msgs/Range (radiation_type 0 ultrasound, 1 infrared).
struct RangeData {
  double stamp = 0.0;
  std::string frame_id;
  std::uint8_t radiation_type = 0;
  float field_of_view = 0.0f, min_range = 0.0f, max_range = 0.0f, range = 0.0f;
};

/// sensor_msgs/JointState (velocity is not used).
struct JointStateData {
  double stamp = 0.0;
  std::vector<std::string> name;
  std::vector<double> position;
  std::vector<double> effort;
};

/// nav_msgs/Odometry: pose in the odom frame, twist in the child frame (base_footprint).
struct OdometryData {
  double stamp = 0.0;
  Pose2 odom_T_base;
  Twist2 twist;
};

/// One diagnostic_msgs/DiagnosticStatus of naoqi_driver's joint diagnostics
/// ("naoqi_driver_joints:<Joint>", level, values "Temperature", ...).
struct JointDiagnosticData {
  std::string name;
  int level = 0;                       ///< 0 OK, 1 WARN, 2 ERROR
  std::vector<std::pair<std::string, std::string>> values;
};

/// naoqi_bridge_msgs/Bumper, HandTouch and HeadTouch all are {uint8 which; uint8 state}.
enum class TouchKind : std::uint8_t { bumper, hand, head };
struct TouchEvent {
  TouchKind kind = TouchKind::bumper;
  std::uint8_t which = 0;   ///< Bumper: right=0 left=1 back=2; HeadTouch: FRONT=1 MIDDLE=2 REAR=3
  bool pressed = false;     ///< state: PRESSED=1, RELEASED=0
};

/// nav_msgs/OccupancyGrid: row-major from the origin cell, -1 unknown, 0..100 occupancy.
struct MapData {
  double resolution = 0.0;
  int width = 0, height = 0;
  Pose2 origin;
  std::vector<std::int8_t> data;
};

// --- names --------------------------------------------------------------------------------------

/// Pepper's joint names (ALMotion, naoqi_driver's joint_states) of the joints the push moves,
/// in JointId order.
const std::array<const char*, kJointCount>& pepper_joint_names() noexcept;
/// naoqi_driver's joint diagnostic name: "naoqi_driver_joints:" + joint name.
std::string joint_diagnostic_name(JointId j);

// --- lasers -------------------------------------------------------------------------------------

/// naoqi_driver merges Pepper's three lasers into one 61-beam scan in base_footprint, from -120
/// to +120 degrees: right laser at indices 0-14, 8 blanks, front at 23-37, 8 blanks, left at
/// 46-60, each range the distance from base_footprint's origin to the hit (not from the laser).
inline constexpr int kNaoqiScanBeams = 61;
inline constexpr float kNaoqiScanAngle = 2.0944f;
/// First index of a laser's block in the merged scan: by layout name (laser_right, laser_front,
/// laser_left), -1 for a laser that naoqi_driver does not publish.
int naoqi_scan_block(const LaserSpec& spec) noexcept;

/// Splits naoqi_driver's merged scan into the layout's lasers: each range becomes the range
/// along that laser's beam (the beam's ray from the laser meets the circle of that radius round
/// base_footprint). filled[i] says which layout lasers the scan carried.
std::string lasers_from_naoqi_scan(const LaserScanData& scan, const SensorLayout& layout,
                                   std::array<LaserFrame, kMaxLasers>& frames, std::array<bool, kMaxLasers>& filled);
/// The merged scan naoqi_driver would publish for these frames (blanks are -1, as it writes).
/// Each range is a float near the distance that converts back to the frame's exact range where
/// one does (most beams), else the nearest (then one float off).
LaserScanData naoqi_scan_from_lasers(const std::array<LaserFrame, kMaxLasers>& frames, const SensorLayout& layout, double stamp);

/// One laser as its own scan (frame = the laser, beam 0 the right-most, ranges from the laser):
/// the form a recording carries when the lasers are sampled at different times.
std::string laser_from_scan(const LaserScanData& scan, const LaserSpec& spec, LaserFrame& frame);
LaserScanData scan_from_laser(const LaserFrame& frame, const LaserSpec& spec, double stamp);

// --- sonars and infrared ------------------------------------------------------------------------

std::string sonar_from_range(const RangeData& range, SonarReading& reading);
RangeData range_from_sonar(const SonarReading& reading, const SonarSpec& spec, double stamp);
/// Pepper's infrared spots as fixed-distance rangers (sensor_msgs/Range, min = max range):
/// -inf (or a range within max_range) is a detection, +inf none.
std::string infrared_from_range(const RangeData& range, bool& detected);
RangeData range_from_infrared(bool detected, const InfraredSpec& spec, double stamp);

// --- joints -------------------------------------------------------------------------------------

/// joint_states: position is the sensed angle (rad), effort the motor current (A; its absolute
/// value is used). Names are matched, the order is free; other joints are ignored.
std::string apply_joint_states(const JointStateData& msg, JointSignals& joints);
/// joint_commands (same message type): position is the commanded angle (ALMotion getAngles
/// with sensors off), which naoqi_driver does not publish.
std::string apply_joint_commands(const JointStateData& msg, JointSignals& joints);
/// Temperatures from naoqi_driver's diagnostics: "Temperature" (deg C) and, when present,
/// "TemperatureStatus" (ALMemory's 0..3); without it the level maps OK 0, WARN 1, ERROR 3.
/// Statuses of other joints are ignored; a status whose values do not parse is an error.
std::string apply_joint_diagnostics(const std::vector<JointDiagnosticData>& statuses, JointSignals& joints);
JointStateData joint_states_from(const JointSignals& joints, double stamp);
JointStateData joint_commands_from(const JointSignals& joints, double stamp);
std::vector<JointDiagnosticData> joint_diagnostics_from(const JointSignals& joints);

// --- touch --------------------------------------------------------------------------------------

/// Applies a bumper or head touch event to the held contact state (hand touches are not used by
/// the step and leave it unchanged). Bumpers map by layout name (bumper_front_right,
/// bumper_front_left, bumper_back).
std::string apply_touch_event(const TouchEvent& event, const SensorLayout& layout, ContactSensors& contacts);
/// The events that turn `before` into `after` (what naoqi_driver publishes on a change).
std::vector<TouchEvent> touch_events_between(const ContactSensors& before, const ContactSensors& after,
                                             const SensorLayout& layout);

// --- odometry, TF and the map -------------------------------------------------------------------

double yaw_from_quaternion(double x, double y, double z, double w) noexcept;
/// {x, y, z, w} of a rotation about z.
std::array<double, 4> quaternion_from_yaw(double yaw) noexcept;
std::string check_odometry(const OdometryData& odom);
/// The map as the step's prior map: above 65 % occupied, below 19.6 % free, else and -1 unknown
/// (map_server's default thresholds, as load_map_server classifies a PGM).
OccupancyGrid grid_from_map(const MapData& map, std::string& error);

// --- outputs ------------------------------------------------------------------------------------

/// What /diagnostics carries for one cycle: level 0 OK (normal operation), 1 WARN (limited,
/// searching the person), 2 ERROR (a safe stop: every negative Status).
struct StatusReport {
  int level = 0;
  std::string message;   ///< describe(status)
  std::vector<std::pair<std::string, std::string>> values;
};
StatusReport status_report(const StepOutput& out, ControlMode mode);
/// The corridor's centre line (map frame), for nav_msgs/Path.
std::vector<Pose2> corridor_poses(const Corridor& corridor);

}  // namespace walkmate::naoqi
