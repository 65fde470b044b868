#include "ros_messages.hpp"

#include <ros/serialization.h>

#include <vector>

namespace walkmate::rosmsg {

namespace {
double stamp_of(const ros::Time& t, const naoqi::StepClock& clock) { return clock.seconds(to_ns(t)); }
}  // namespace

naoqi::LaserScanData from_ros(const sensor_msgs::LaserScan& m, const naoqi::StepClock& clock) {
  naoqi::LaserScanData s;
  s.stamp = stamp_of(m.header.stamp, clock);
  s.frame_id = m.header.frame_id;
  s.angle_min = m.angle_min;
  s.angle_max = m.angle_max;
  s.angle_increment = m.angle_increment;
  s.range_min = m.range_min;
  s.range_max = m.range_max;
  s.ranges = m.ranges;
  return s;
}

naoqi::RangeData from_ros(const sensor_msgs::Range& m, const naoqi::StepClock& clock) {
  naoqi::RangeData r;
  r.stamp = stamp_of(m.header.stamp, clock);
  r.frame_id = m.header.frame_id;
  r.radiation_type = m.radiation_type;
  r.field_of_view = m.field_of_view;
  r.min_range = m.min_range;
  r.max_range = m.max_range;
  r.range = m.range;
  return r;
}

naoqi::JointStateData from_ros(const sensor_msgs::JointState& m, const naoqi::StepClock& clock) {
  naoqi::JointStateData j;
  j.stamp = stamp_of(m.header.stamp, clock);
  j.name = m.name;
  j.position = m.position;
  j.effort = m.effort;
  return j;
}

naoqi::OdometryData from_ros(const nav_msgs::Odometry& m, const naoqi::StepClock& clock) {
  naoqi::OdometryData o;
  o.stamp = stamp_of(m.header.stamp, clock);
  const auto& q = m.pose.pose.orientation;
  o.odom_T_base = Pose2{m.pose.pose.position.x, m.pose.pose.position.y, naoqi::yaw_from_quaternion(q.x, q.y, q.z, q.w)};
  o.twist = Twist2{m.twist.twist.linear.x, m.twist.twist.linear.y, m.twist.twist.angular.z};
  return o;
}

std::vector<naoqi::JointDiagnosticData> from_ros(const diagnostic_msgs::DiagnosticArray& m) {
  std::vector<naoqi::JointDiagnosticData> out;
  for (const auto& st : m.status) {
    naoqi::JointDiagnosticData d;
    d.name = st.name;
    d.level = st.level;
    for (const auto& kv : st.values) d.values.emplace_back(kv.key, kv.value);
    out.push_back(std::move(d));
  }
  return out;
}

naoqi::MapData from_ros(const nav_msgs::OccupancyGrid& m) {
  naoqi::MapData d;
  d.resolution = m.info.resolution;
  d.width = static_cast<int>(m.info.width);
  d.height = static_cast<int>(m.info.height);
  const auto& q = m.info.origin.orientation;
  d.origin = Pose2{m.info.origin.position.x, m.info.origin.position.y, naoqi::yaw_from_quaternion(q.x, q.y, q.z, q.w)};
  d.data = m.data;
  return d;
}

std::string touch_from_ros(const topic_tools::ShapeShifter& m, naoqi::TouchKind kind, naoqi::TouchEvent& event) {
  event.kind = kind;
  const std::string type = m.getDataType();
  if (type == "std_msgs/UInt8MultiArray") {
    const auto a = m.instantiate<std_msgs::UInt8MultiArray>();
    if (!a || a->data.size() != 2) {
      return type + ": data must be [which, state], got " + std::to_string(a ? a->data.size() : 0) + " values";
    }
    event.which = a->data[0];
    event.pressed = a->data[1] != 0;
    return {};
  }
  if (type == "naoqi_bridge_msgs/Bumper" || type == "naoqi_bridge_msgs/HandTouch" || type == "naoqi_bridge_msgs/HeadTouch") {
    if (m.size() != 2) return type + ": " + std::to_string(m.size()) + " bytes, expected two uint8 (which, state)";
    std::vector<std::uint8_t> bytes(2);
    ros::serialization::OStream out(bytes.data(), 2);
    m.write(out);
    event.which = bytes[0];
    event.pressed = bytes[1] != 0;
    return {};
  }
  return "touch topic: type " + type + ": expected naoqi_bridge_msgs/Bumper, HandTouch, HeadTouch or std_msgs/UInt8MultiArray";
}

std_msgs::UInt8MultiArray touch_to_ros(const naoqi::TouchEvent& e) {
  std_msgs::UInt8MultiArray m;
  m.data = {e.which, static_cast<std::uint8_t>(e.pressed ? 1 : 0)};
  return m;
}

sensor_msgs::LaserScan to_ros(const naoqi::LaserScanData& s, std::int64_t stamp_ns) {
  sensor_msgs::LaserScan m;
  m.header.stamp = from_ns(stamp_ns);
  m.header.frame_id = s.frame_id;
  m.angle_min = s.angle_min;
  m.angle_max = s.angle_max;
  m.angle_increment = s.angle_increment;
  m.range_min = s.range_min;
  m.range_max = s.range_max;
  m.ranges = s.ranges;
  return m;
}

sensor_msgs::Range to_ros(const naoqi::RangeData& r, std::int64_t stamp_ns) {
  sensor_msgs::Range m;
  m.header.stamp = from_ns(stamp_ns);
  m.header.frame_id = r.frame_id;
  m.radiation_type = r.radiation_type;
  m.field_of_view = r.field_of_view;
  m.min_range = r.min_range;
  m.max_range = r.max_range;
  m.range = r.range;
  return m;
}

sensor_msgs::JointState to_ros(const naoqi::JointStateData& j, std::int64_t stamp_ns) {
  sensor_msgs::JointState m;
  m.header.stamp = from_ns(stamp_ns);
  m.name = j.name;
  m.position = j.position;
  m.effort = j.effort;
  return m;
}

nav_msgs::Odometry odometry_to_ros(const Pose2& odom_T_base, const Twist2& twist, std::int64_t stamp_ns) {
  nav_msgs::Odometry m;
  m.header.stamp = from_ns(stamp_ns);
  m.header.frame_id = "odom";
  m.child_frame_id = "base_footprint";
  m.pose.pose.position.x = odom_T_base.x;
  m.pose.pose.position.y = odom_T_base.y;
  const auto q = naoqi::quaternion_from_yaw(odom_T_base.yaw);
  m.pose.pose.orientation.x = q[0];
  m.pose.pose.orientation.y = q[1];
  m.pose.pose.orientation.z = q[2];
  m.pose.pose.orientation.w = q[3];
  m.twist.twist.linear.x = twist.vx;
  m.twist.twist.linear.y = twist.vy;
  m.twist.twist.angular.z = twist.omega;
  return m;
}

diagnostic_msgs::DiagnosticArray to_ros(const std::vector<naoqi::JointDiagnosticData>& d, std::int64_t stamp_ns) {
  diagnostic_msgs::DiagnosticArray m;
  m.header.stamp = from_ns(stamp_ns);
  for (const auto& s : d) {
    diagnostic_msgs::DiagnosticStatus st;
    st.name = s.name;
    st.level = static_cast<std::uint8_t>(s.level);
    st.hardware_id = s.name.substr(s.name.find(':') + 1);
    for (const auto& [k, v] : s.values) {
      diagnostic_msgs::KeyValue kv;
      kv.key = k;
      kv.value = v;
      st.values.push_back(kv);
    }
    m.status.push_back(st);
  }
  return m;
}

diagnostic_msgs::DiagnosticStatus to_ros(const naoqi::StatusReport& r, const std::string& name) {
  diagnostic_msgs::DiagnosticStatus st;
  st.name = name;
  st.hardware_id = "walkmate";
  st.level = static_cast<std::uint8_t>(r.level);
  st.message = r.message;
  for (const auto& [k, v] : r.values) {
    diagnostic_msgs::KeyValue kv;
    kv.key = k;
    kv.value = v;
    st.values.push_back(kv);
  }
  return st;
}

}  // namespace walkmate::rosmsg
