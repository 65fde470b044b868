#include "walk_bag.hpp"

#include <geometry_msgs/PointStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <rosbag/bag.h>
#include <tf2_msgs/TFMessage.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

#include "ros_messages.hpp"
#include "walkmate/bench/runner.hpp"
#include "walkmate/scenario/scenario.hpp"
#include "walkmate/sim/simulation.hpp"
#include "walkmate_ros/naoqi_adapter.hpp"

namespace walkmate::bench {

namespace {

/// The bag's clock: the walk's time plus a whole number of seconds (ROS time 0 means "unset").
constexpr std::int64_t kBagEpochNs = 1000LL * 1000000000LL;

std::int64_t bag_ns(double t) { return kBagEpochNs + static_cast<std::int64_t>(std::llround(t * 1e9)); }

/// Wraps the controller and keeps every cycle's input and output.
class CycleRecorder final : public Controller {
 public:
  explicit CycleRecorder(Controller& inner) : inner_(inner) {}
  const char* name() const noexcept override { return inner_.name(); }
  void set_route(const std::vector<Vec2>& route) override {
    route_ = route;
    inner_.set_route(route);
  }
  Status step(const StepInput& in, StepOutput& out) noexcept override {
    const Status s = inner_.step(in, out);
    cycles_.push_back({in, out});
    return s;
  }
  struct Cycle {
    StepInput in;
    StepOutput out;
  };
  const std::vector<Cycle>& cycles() const { return cycles_; }
  const std::vector<Vec2>& route() const { return route_; }
  void reserve(std::size_t n) { cycles_.reserve(n); }

 private:
  Controller& inner_;
  std::vector<Cycle> cycles_;
  std::vector<Vec2> route_;
};

template <class T>
bool changed(const Stamped<T>& before, const Stamped<T>& after) {
  if (!after.received()) return false;
  if (!before.received()) return true;
  // A new stamp, or new values under an old stamp (a stuck clock): either is a message.
  return before.stamp != after.stamp || std::memcmp(&before.value, &after.value, sizeof(T)) != 0;
}

/// A connection header that rosbag play republishes as latched (a given header replaces the
/// default one, so it carries the type's fields too).
template <class M>
boost::shared_ptr<ros::M_string> latched() {
  auto h = boost::make_shared<ros::M_string>();
  (*h)["type"] = ros::message_traits::datatype<M>();
  (*h)["md5sum"] = ros::message_traits::md5sum<M>();
  (*h)["message_definition"] = ros::message_traits::definition<M>();
  (*h)["latching"] = "1";
  (*h)["callerid"] = "/walkmate_bench";
  return h;
}

nav_msgs::OccupancyGrid map_message(const OccupancyGrid& g, std::int64_t stamp_ns) {
  nav_msgs::OccupancyGrid m;
  m.header.stamp = rosmsg::from_ns(stamp_ns);
  m.header.frame_id = "map";
  m.info.map_load_time = m.header.stamp;
  m.info.resolution = static_cast<float>(g.resolution());
  m.info.width = static_cast<std::uint32_t>(g.width());
  m.info.height = static_cast<std::uint32_t>(g.height());
  m.info.origin.position.x = g.map_T_grid().x;
  m.info.origin.position.y = g.map_T_grid().y;
  const auto q = naoqi::quaternion_from_yaw(g.map_T_grid().yaw);
  m.info.origin.orientation.z = q[2];
  m.info.origin.orientation.w = q[3];
  m.data.resize(g.cells().size());
  for (std::size_t i = 0; i < g.cells().size(); ++i) {
    const Cell c = g.cells()[i];
    m.data[i] = static_cast<std::int8_t>(c == Cell::free ? 0 : (c == Cell::occupied ? 100 : -1));
  }
  return m;
}

geometry_msgs::TransformStamped transform(const char* parent, const char* child, const Pose2& p, std::int64_t stamp_ns) {
  geometry_msgs::TransformStamped t;
  t.header.stamp = rosmsg::from_ns(stamp_ns);
  t.header.frame_id = parent;
  t.child_frame_id = child;
  t.transform.translation.x = p.x;
  t.transform.translation.y = p.y;
  const auto q = naoqi::quaternion_from_yaw(p.yaw);
  t.transform.rotation.z = q[2];
  t.transform.rotation.w = q[3];
  return t;
}

std::string topic_suffix(const std::string& name) {
  const auto p = name.find('_');
  return p == std::string::npos ? name : name.substr(p + 1);
}

void write_cycles(rosbag::Bag& bag, const CycleRecorder& rec, const SensorLayout& layout, const OccupancyGrid& map,
                  ControlMode mode) {
  const std::int64_t t0 = bag_ns(0.0);
  bag.write("/map", rosmsg::from_ns(t0), map_message(map, t0), latched<nav_msgs::OccupancyGrid>());
  tf2_msgs::TFMessage statics;
  // The walk's localised pose is its odometry: map and odom coincide.
  statics.transforms.push_back(transform("map", "odom", Pose2{}, t0));
  bag.write("/tf_static", rosmsg::from_ns(t0), statics, latched<tf2_msgs::TFMessage>());
  nav_msgs::Path route;
  route.header.stamp = rosmsg::from_ns(t0);
  route.header.frame_id = "map";
  for (const Vec2& p : rec.route()) {
    geometry_msgs::PoseStamped ps;
    ps.header = route.header;
    ps.pose.position.x = p.x;
    ps.pose.position.y = p.y;
    ps.pose.orientation.w = 1.0;
    route.poses.push_back(ps);
  }
  bag.write("/walkmate/route", rosmsg::from_ns(t0), route, latched<nav_msgs::Path>());

  StepInput prev;  // nothing received yet
  bool first = true;
  for (const CycleRecorder::Cycle& c : rec.cycles()) {
    const StepInput& in = c.in;
    for (std::size_t l = 0; l < layout.lasers.size() && l < in.sensors.lasers.size(); ++l) {
      const auto& s = in.sensors.lasers[l];
      if (!changed(prev.sensors.lasers[l], s)) continue;
      const std::int64_t ns = bag_ns(s.stamp);
      bag.write("/naoqi_driver/laser/" + topic_suffix(layout.lasers[l].name), rosmsg::from_ns(ns),
                rosmsg::to_ros(naoqi::scan_from_laser(s.value, layout.lasers[l], s.stamp), ns));
    }
    for (std::size_t i = 0; i < layout.sonars.size() && i < in.sensors.sonars.size(); ++i) {
      const auto& s = in.sensors.sonars[i];
      if (!changed(prev.sensors.sonars[i], s)) continue;
      const std::int64_t ns = bag_ns(s.stamp);
      bag.write("/naoqi_driver/sonar/" + topic_suffix(layout.sonars[i].name), rosmsg::from_ns(ns),
                rosmsg::to_ros(naoqi::range_from_sonar(s.value, layout.sonars[i], s.stamp), ns));
    }
    const auto& contacts = in.sensors.contacts;
    if (contacts.received()) {
      const std::int64_t ns = bag_ns(contacts.stamp);
      for (std::size_t i = 0; i < layout.infrared.size() && i < contacts.value.infrared.size(); ++i) {
        if (!first && prev.sensors.contacts.value.infrared[i] == contacts.value.infrared[i]) continue;
        bag.write("/naoqi_driver/infrared/" + topic_suffix(layout.infrared[i].name), rosmsg::from_ns(ns),
                  rosmsg::to_ros(naoqi::range_from_infrared(contacts.value.infrared[i], layout.infrared[i], contacts.stamp), ns));
      }
      for (const naoqi::TouchEvent& e : naoqi::touch_events_between(prev.sensors.contacts.value, contacts.value, layout)) {
        const char* topic = e.kind == naoqi::TouchKind::bumper ? "/naoqi_driver/bumper" : "/naoqi_driver/head_touch";
        bag.write(topic, rosmsg::from_ns(ns), rosmsg::touch_to_ros(e));
      }
    }
    if (changed(prev.joints, in.joints)) {
      const std::int64_t ns = bag_ns(in.joints.stamp);
      bag.write("/joint_states", rosmsg::from_ns(ns), rosmsg::to_ros(naoqi::joint_states_from(in.joints.value, in.joints.stamp), ns));
      bag.write("/naoqi_driver/joint_commands", rosmsg::from_ns(ns),
                rosmsg::to_ros(naoqi::joint_commands_from(in.joints.value, in.joints.stamp), ns));
      bool thermal_changed = first || !prev.joints.received();
      for (std::size_t j = 0; j < static_cast<std::size_t>(kJointCount) && !thermal_changed; ++j) {
        thermal_changed = prev.joints.value.joints[j].temperature != in.joints.value.joints[j].temperature ||
                          prev.joints.value.joints[j].temperature_status != in.joints.value.joints[j].temperature_status;
      }
      if (thermal_changed) {
        bag.write("/diagnostics", rosmsg::from_ns(ns), rosmsg::to_ros(naoqi::joint_diagnostics_from(in.joints.value), ns));
      }
    }
    if (changed(prev.map_T_base, in.map_T_base) || changed(prev.base_velocity, in.base_velocity)) {
      const std::int64_t ns = bag_ns(in.map_T_base.stamp);
      bag.write("/naoqi_driver/odom", rosmsg::from_ns(ns), rosmsg::odometry_to_ros(in.map_T_base.value, in.base_velocity.value, ns));
      tf2_msgs::TFMessage tf;
      tf.transforms.push_back(transform("odom", "base_footprint", in.map_T_base.value, ns));
      bag.write("/tf", rosmsg::from_ns(ns), tf);
    }

    if (changed(prev.person, in.person)) {  // follow mode: the therapist's designation at the start
      geometry_msgs::PointStamped p;
      p.header.stamp = rosmsg::from_ns(bag_ns(in.person.stamp));
      p.header.frame_id = "map";
      p.point.x = in.person.value.position.x;
      p.point.y = in.person.value.position.y;
      bag.write("/walkmate/person", p.header.stamp, p);
    }

    // What the in-process step answered to this input.
    const std::int64_t now_ns = bag_ns(in.now);
    geometry_msgs::TwistStamped cmd;
    cmd.header.stamp = rosmsg::from_ns(now_ns);
    cmd.header.frame_id = "base_footprint";
    cmd.twist.linear.x = c.out.command.vx;
    cmd.twist.linear.y = c.out.command.vy;
    cmd.twist.angular.z = c.out.command.omega;
    bag.write("/walkmate/reference/cmd_vel_stamped", cmd.header.stamp, cmd);
    bag.write("/walkmate/reference/status", cmd.header.stamp, rosmsg::to_ros(naoqi::status_report(c.out, mode), "walkmate: control"));
    prev = in;
    first = false;
  }
}

}  // namespace

int write_walk_bag(const std::string& scenario_file, const std::string& controller, const std::string& bag_path) {
  try {
    const Scenario s = load_scenario(scenario_file);
    const sim::Simulation simulation(s);
    const ControllerSetup setup{s, simulation.prior_map(), simulation.config().layout};
    const std::string name = controller.empty() ? default_controller(s) : controller;
    std::unique_ptr<Controller> c = make_controller(name, setup);
    CycleRecorder rec(*c);
    rec.reserve(static_cast<std::size_t>(s.duration / simulation.config().dt) + 2);
    const sim::RunLog log = simulation.run(rec);
    const std::filesystem::path parent = std::filesystem::path(bag_path).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent);
    rosbag::Bag bag(bag_path, rosbag::bagmode::Write);
    const ControlMode mode = s.mode;
    write_cycles(bag, rec, simulation.config().layout, simulation.prior_map(), mode);
    bag.close();
    std::printf("bag: %s: %s with %s, %zu cycles (%.2f s), %d collisions, %s\n", bag_path.c_str(), s.name.c_str(),
                name.c_str(), rec.cycles().size(), log.end_time, log.collisions,
                log.reached_goal ? "goal reached" : "goal not reached");
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: --bag %s: %s\n", bag_path.c_str(), e.what());
    return 2;
  }
}

}  // namespace walkmate::bench
