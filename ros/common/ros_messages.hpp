#pragma once
// Field copies between ROS 1 messages and the adapter's plain mirrors (walkmate_ros/
// naoqi_adapter.hpp). Nothing here decides anything: the conversions live in the adapter.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <ros/time.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/Range.h>
#include <std_msgs/UInt8MultiArray.h>
#include <topic_tools/shape_shifter.h>

#include <cstdint>
#include <string>

#include "walkmate_ros/input_assembler.hpp"
#include "walkmate_ros/naoqi_adapter.hpp"

namespace walkmate::rosmsg {

inline std::int64_t to_ns(const ros::Time& t) { return static_cast<std::int64_t>(t.toNSec()); }
inline ros::Time from_ns(std::int64_t ns) {
  ros::Time t;
  t.fromNSec(static_cast<std::uint64_t>(ns));
  return t;
}

naoqi::LaserScanData from_ros(const sensor_msgs::LaserScan& m, const naoqi::StepClock& clock);
naoqi::RangeData from_ros(const sensor_msgs::Range& m, const naoqi::StepClock& clock);
naoqi::JointStateData from_ros(const sensor_msgs::JointState& m, const naoqi::StepClock& clock);
naoqi::OdometryData from_ros(const nav_msgs::Odometry& m, const naoqi::StepClock& clock);
std::vector<naoqi::JointDiagnosticData> from_ros(const diagnostic_msgs::DiagnosticArray& m);
naoqi::MapData from_ros(const nav_msgs::OccupancyGrid& m);
/// naoqi_bridge_msgs/Bumper, HandTouch or HeadTouch (two uint8: which, state) or its
/// std_msgs/UInt8MultiArray equivalent (data = [which, state]), read without naoqi_bridge_msgs.
std::string touch_from_ros(const topic_tools::ShapeShifter& m, naoqi::TouchKind kind, naoqi::TouchEvent& event);

/// To ROS, with stamps given in nanoseconds (the bag writer's clock).
std_msgs::UInt8MultiArray touch_to_ros(const naoqi::TouchEvent& e);
sensor_msgs::LaserScan to_ros(const naoqi::LaserScanData& s, std::int64_t stamp_ns);
sensor_msgs::Range to_ros(const naoqi::RangeData& r, std::int64_t stamp_ns);
sensor_msgs::JointState to_ros(const naoqi::JointStateData& j, std::int64_t stamp_ns);
nav_msgs::Odometry odometry_to_ros(const Pose2& odom_T_base, const Twist2& twist, std::int64_t stamp_ns);
diagnostic_msgs::DiagnosticArray to_ros(const std::vector<naoqi::JointDiagnosticData>& d, std::int64_t stamp_ns);
diagnostic_msgs::DiagnosticStatus to_ros(const naoqi::StatusReport& r, const std::string& name);

}  // namespace walkmate::rosmsg
