// walkmate_ros: the shared-control step on Pepper, between naoqi_driver's topics and /cmd_vel.
// Every conversion is the ROS-free adapter's (walkmate_ros/*.hpp); this file subscribes,
// publishes, serves the therapist's controls and paces the step at the configured rate (50 Hz).
//
// Pacing: cycles are multiples of the period on the ROS clock. Each cycle's input holds the
// messages stamped at or before the cycle time minus ~step_delay, so that with a delay a little
// longer than the network's, a cycle's input depends on the stamps only. On the wall clock the
// node steps the newest cycle (a late cycle is skipped and counted); on a simulated clock
// (use_sim_time, a replayed bag) it steps every cycle, so that replay is exact.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/PointStamped.h>
#include <geometry_msgs/Twist.h>
#include <geometry_msgs/TwistStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/Range.h>
#include <std_msgs/Float64.h>
#include <std_msgs/Int32.h>
#include <std_srvs/SetBool.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/transform_listener.h>
#include <topic_tools/shape_shifter.h>
#include <visualization_msgs/MarkerArray.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ros_messages.hpp"
#include "walkmate/controller/shared_controller.hpp"
#include "walkmate/core/error.hpp"
#include "walkmate/map/occupancy_grid.hpp"
#include "walkmate_ros/input_assembler.hpp"
#include "walkmate_ros/naoqi_adapter.hpp"
#include "walkmate_ros/node_config.hpp"

namespace walkmate::rosnode {

namespace {

/// "laser_front" -> "front": naoqi_driver's topic suffix for a layout name.
std::string suffix(const std::string& name) {
  const auto p = name.find('_');
  return p == std::string::npos ? name : name.substr(p + 1);
}

}  // namespace

class WalkmateNode {
 public:
  WalkmateNode(ros::NodeHandle nh, ros::NodeHandle pnh);
  /// The node's loop; returns the process exit status.
  int run();

 private:
  void read_parameters();
  void configure_controller();
  void subscribe();
  void advertise();
  void report_input(const std::string& source, const std::string& error);
  /// False when the cycle has to wait (on a simulated clock, for what carries no stamp).
  bool step_cycle(std::int64_t cycle, bool hold_for_unstamped);
  void publish(const StepOutput& out, std::int64_t cycle_ns);
  void publish_waiting(const std::string& missing, std::int64_t cycle_ns);
  void publish_visuals(const StepOutput& out, const ros::Time& stamp);
  bool localisation(Pose2& map_T_odom);

  ros::NodeHandle nh_, pnh_;
  // Parameters.
  std::string config_file_, map_yaml_, driver_ns_, laser_input_;
  std::string map_frame_, odom_frame_, base_frame_;
  naoqi::NodeOptions options_;
  double step_delay_s_ = 0.0;
  bool require_route_ = false;

  SharedControllerConfig file_config_;  // as read from ~config_file
  std::string mode_param_;              // ~mode; empty: the file's mode
  SharedControllerConfig config_;
  std::unique_ptr<SharedController> controller_;
  std::shared_ptr<const OccupancyGrid> map_;
  std::vector<Vec2> route_;
  bool have_route_ = false;
  bool locked_ = true;

  std::unique_ptr<naoqi::StepClock> clock_;
  std::unique_ptr<naoqi::InputAssembler> inputs_;
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  Pose2 map_T_odom_;
  bool have_map_T_odom_ = false;
  bool started_ = false;
  std::int64_t last_cycle_ = 0;
  bool have_last_cycle_ = false;
  std::size_t skipped_cycles_ = 0;
  StepInput in_;
  StepOutput out_;

  std::vector<ros::Subscriber> subs_;
  std::vector<ros::ServiceServer> services_;
  ros::Publisher cmd_vel_, cmd_stamped_, diagnostics_, status_, compliance_, push_, intent_, corridor_, markers_;
};

WalkmateNode::WalkmateNode(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {
  read_parameters();
  file_config_ = naoqi::load_node_controller_config(config_file_);
  if (mode_param_.empty()) options_.mode = file_config_.mode;  // the file's mode unless ~mode is given
  clock_ = std::make_unique<naoqi::StepClock>(file_config_.planner.control.rate_hz);
  locked_ = options_.start_locked;
  if (!map_yaml_.empty()) map_ = std::make_shared<const OccupancyGrid>(load_map_server(map_yaml_));
  // Without a map file the controller is configured when /map arrives (once: its planner's
  // seeded sampler then draws as in a recorded run).
  config_ = naoqi::controller_config(file_config_, options_);
  if (map_) configure_controller();
  inputs_ = std::make_unique<naoqi::InputAssembler>(config_.layout);
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_);
  advertise();
  subscribe();
}

void WalkmateNode::read_parameters() {
  pnh_.param<std::string>("config_file", config_file_, "");
  pnh_.param<std::string>("map_yaml", map_yaml_, "");
  pnh_.param<std::string>("driver_ns", driver_ns_, "/naoqi_driver");
  pnh_.param<std::string>("laser_input", laser_input_, "merged");
  pnh_.param<std::string>("map_frame", map_frame_, "map");
  pnh_.param<std::string>("odom_frame", odom_frame_, "odom");
  pnh_.param<std::string>("base_frame", base_frame_, "base_footprint");
  pnh_.param<std::string>("mode", mode_param_, "");
  if (!mode_param_.empty() && !naoqi::parse_mode(mode_param_, options_.mode)) {
    throw InputError("~mode", "mode", mode_param_, "expected assisted, non_assisted or follow");
  }
  pnh_.param("start_locked", options_.start_locked, true);
  pnh_.param("inline_planning", options_.inline_planning, false);
  int seed = 0;
  pnh_.param("planning_seed", seed, 0);
  if (seed < 0) throw InputError("~planning_seed", "planning_seed", std::to_string(seed), "must be >= 0");
  options_.planning_seed = static_cast<unsigned long>(seed);
  pnh_.param("planning_time_budget", options_.planning_time_budget_s, 0.0);
  pnh_.param("step_delay", step_delay_s_, 0.0);
  if (!(step_delay_s_ >= 0.0 && step_delay_s_ <= 1.0)) {
    throw InputError("~step_delay", "step_delay", std::to_string(step_delay_s_), "expected 0..1 s");
  }
  pnh_.param("require_route", require_route_, false);
  if (laser_input_ != "merged" && laser_input_ != "per_laser") {
    throw InputError("~laser_input", "laser_input", laser_input_, "expected merged (naoqi_driver's scan) or per_laser");
  }
}

void WalkmateNode::configure_controller() {
  config_ = naoqi::controller_config(file_config_, options_);
  auto c = std::make_unique<SharedController>();
  c->configure(config_, map_);
  if (have_route_) c->set_route(route_);
  c->set_locked(locked_);
  controller_ = std::move(c);
}

void WalkmateNode::report_input(const std::string& source, const std::string& error) {
  if (!error.empty()) ROS_ERROR_STREAM_THROTTLE(1.0, source << ": message not used: " << error);
}

void WalkmateNode::subscribe() {
  const std::size_t q = 1000;  // deep queues: a replayed bag must lose nothing while a step runs
  const auto& layout = config_.layout;
  if (laser_input_ == "merged") {
    subs_.push_back(nh_.subscribe<sensor_msgs::LaserScan>(driver_ns_ + "/laser", q, [this](const sensor_msgs::LaserScan::ConstPtr& m) {
      report_input("laser", inputs_->add_naoqi_scan(rosmsg::from_ros(*m, *clock_)));
    }));
  } else {
    for (std::size_t i = 0; i < layout.lasers.size(); ++i) {
      const int index = static_cast<int>(i);
      const std::string topic = driver_ns_ + "/laser/" + suffix(layout.lasers[i].name);
      subs_.push_back(nh_.subscribe<sensor_msgs::LaserScan>(topic, q, [this, index, topic](const sensor_msgs::LaserScan::ConstPtr& m) {
        report_input(topic, inputs_->add_laser_scan(index, rosmsg::from_ros(*m, *clock_)));
      }));
    }
  }
  for (std::size_t i = 0; i < layout.sonars.size(); ++i) {
    const int index = static_cast<int>(i);
    const std::string topic = driver_ns_ + "/sonar/" + suffix(layout.sonars[i].name);
    subs_.push_back(nh_.subscribe<sensor_msgs::Range>(topic, q, [this, index, topic](const sensor_msgs::Range::ConstPtr& m) {
      report_input(topic, inputs_->add_sonar(index, rosmsg::from_ros(*m, *clock_)));
    }));
  }
  for (std::size_t i = 0; i < layout.infrared.size(); ++i) {
    const int index = static_cast<int>(i);
    const std::string topic = driver_ns_ + "/infrared/" + suffix(layout.infrared[i].name);
    subs_.push_back(nh_.subscribe<sensor_msgs::Range>(topic, q, [this, index, topic](const sensor_msgs::Range::ConstPtr& m) {
      report_input(topic, inputs_->add_infrared(index, rosmsg::from_ros(*m, *clock_)));
    }));
  }
  subs_.push_back(nh_.subscribe<sensor_msgs::JointState>("/joint_states", q, [this](const sensor_msgs::JointState::ConstPtr& m) {
    report_input("/joint_states", inputs_->add_joint_states(rosmsg::from_ros(*m, *clock_)));
  }));
  subs_.push_back(nh_.subscribe<sensor_msgs::JointState>(driver_ns_ + "/joint_commands", q, [this](const sensor_msgs::JointState::ConstPtr& m) {
    report_input("joint_commands", inputs_->add_joint_commands(rosmsg::from_ros(*m, *clock_)));
  }));
  subs_.push_back(nh_.subscribe<diagnostic_msgs::DiagnosticArray>("/diagnostics", q, [this](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
    bool joints = false;  // naoqi_driver's joint statuses; the node's own status comes back here too
    for (const auto& st : m->status) joints = joints || st.name.rfind("naoqi_driver_joints:", 0) == 0;
    if (!joints) return;
    report_input("/diagnostics", inputs_->add_joint_diagnostics(clock_->seconds(rosmsg::to_ns(m->header.stamp)), rosmsg::from_ros(*m)));
  }));
  subs_.push_back(nh_.subscribe<nav_msgs::Odometry>(driver_ns_ + "/odom", q, [this](const nav_msgs::Odometry::ConstPtr& m) {
    report_input("odom", inputs_->add_odometry(rosmsg::from_ros(*m, *clock_)));
  }));
  // Touch events carry no stamp (naoqi_bridge_msgs has no header): they count from arrival.
  const std::pair<const char*, naoqi::TouchKind> touches[] = {
      {"/bumper", naoqi::TouchKind::bumper}, {"/hand_touch", naoqi::TouchKind::hand}, {"/head_touch", naoqi::TouchKind::head}};
  for (const auto& [name, kind] : touches) {
    const std::string topic = driver_ns_ + name;
    const naoqi::TouchKind k = kind;
    subs_.push_back(nh_.subscribe<topic_tools::ShapeShifter>(topic, q, [this, topic, k](const topic_tools::ShapeShifter::ConstPtr& m) {
      naoqi::TouchEvent e;
      std::string error = rosmsg::touch_from_ros(*m, k, e);
      if (error.empty()) error = inputs_->add_touch(clock_->seconds(rosmsg::to_ns(ros::Time::now())), e);
      report_input(topic, error);
    }));
  }
  subs_.push_back(nh_.subscribe<geometry_msgs::PointStamped>("/walkmate/person", q, [this](const geometry_msgs::PointStamped::ConstPtr& m) {
    inputs_->add_person(clock_->seconds(rosmsg::to_ns(m->header.stamp)), PersonObservation{{m->point.x, m->point.y}, {}, 1.0});
  }));
  subs_.push_back(pnh_.subscribe<nav_msgs::Path>("route", 1, [this](const nav_msgs::Path::ConstPtr& m) {
    route_.clear();
    for (const auto& p : m->poses) route_.emplace_back(p.pose.position.x, p.pose.position.y);
    have_route_ = true;
    if (controller_) controller_->set_route(route_);
    ROS_INFO_STREAM("walkmate: route of " << route_.size() << " points");
  }));
  if (map_yaml_.empty()) {
    subs_.push_back(nh_.subscribe<nav_msgs::OccupancyGrid>("/map", 1, [this](const nav_msgs::OccupancyGrid::ConstPtr& m) {
      std::string error;
      OccupancyGrid grid = naoqi::grid_from_map(rosmsg::from_ros(*m), error);
      if (!error.empty()) {
        ROS_ERROR_STREAM("/map: not used: " << error);
        return;
      }
      map_ = std::make_shared<const OccupancyGrid>(std::move(grid));
      configure_controller();
      ROS_INFO_STREAM("walkmate: map " << m->info.width << " x " << m->info.height << " from /map");
    }));
  }
  subs_.push_back(pnh_.subscribe<std_msgs::Int32>("designate_track", 1, [this](const std_msgs::Int32::ConstPtr& m) {
    const bool ok = controller_ && controller_->designate_person(m->data, in_.now);
    ROS_INFO_STREAM("walkmate: designate track " << m->data << (ok ? ": following" : ": no such track"));
  }));

  // The therapist's controls.
  services_.push_back(pnh_.advertiseService<std_srvs::SetBool::Request, std_srvs::SetBool::Response>(
      "lock", [this](std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res) {
        locked_ = req.data;
        if (controller_) controller_->set_locked(locked_);
        res.success = true;
        res.message = locked_ ? "motion locked" : "motion unlocked";
        return true;
      }));
  services_.push_back(pnh_.advertiseService<std_srvs::Trigger::Request, std_srvs::Trigger::Response>(
      "reset_latch", [this](std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
        res.success = controller_ && controller_->reset_bumper_latch();
        res.message = res.success ? "bumper latch reset" : "a bumper is still pressed: the latch stays";
        return true;
      }));
  services_.push_back(pnh_.advertiseService<std_srvs::Trigger::Request, std_srvs::Trigger::Response>(
      "designate_nearest", [this](std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
        if (options_.mode != ControlMode::follow) {
          res.success = false;
          res.message = std::string("the mode is ") + to_string(options_.mode) + ": designating a person needs follow mode";
          return true;
        }
        if (!controller_ || !in_.map_T_base.received()) {
          res.success = false;
          res.message = "no base pose yet";
          return true;
        }
        const int id = controller_->designate_nearest_person_behind(in_.map_T_base.value, in_.now);
        res.success = id != 0;
        res.message = id != 0 ? "following track " + std::to_string(id) : "nobody seen behind the robot: turning to look";
        return true;
      }));
  for (const char* mode : {"assisted", "non_assisted", "follow"}) {
    const std::string name = mode;
    services_.push_back(pnh_.advertiseService<std_srvs::Trigger::Request, std_srvs::Trigger::Response>(
        "mode/" + name, [this, name](std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
          naoqi::parse_mode(name, options_.mode);
          // A new mode starts locked: the therapist unlocks it when the person is ready.
          locked_ = true;
          try {
            config_ = naoqi::controller_config(file_config_, options_);
            if (map_) configure_controller();
          } catch (const std::exception& e) {
            res.success = false;
            res.message = e.what();
            return true;
          }
          res.success = true;
          res.message = "mode " + name + ", motion locked";
          return true;
        }));
  }
}

void WalkmateNode::advertise() {
  cmd_vel_ = nh_.advertise<geometry_msgs::Twist>("/cmd_vel", 1000);
  cmd_stamped_ = pnh_.advertise<geometry_msgs::TwistStamped>("cmd_vel_stamped", 1000);
  diagnostics_ = nh_.advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics", 1000);
  status_ = pnh_.advertise<diagnostic_msgs::DiagnosticStatus>("status", 1000);
  compliance_ = pnh_.advertise<std_msgs::Float64>("compliance", 10);
  push_ = pnh_.advertise<std_msgs::Float64>("push_force", 10);
  intent_ = pnh_.advertise<geometry_msgs::TwistStamped>("intent", 10);
  corridor_ = pnh_.advertise<nav_msgs::Path>("corridor", 1, true);
  markers_ = pnh_.advertise<visualization_msgs::MarkerArray>("markers", 1);
}

bool WalkmateNode::localisation(Pose2& map_T_odom) {
  // The newest map -> odom; a localiser publishes it at its own (low) rate, so the last one
  // holds between updates (and over a TF buffer cleared by a jump of a simulated clock).
  try {
    const auto t = tf_buffer_.lookupTransform(map_frame_, odom_frame_, ros::Time(0));
    const auto& q = t.transform.rotation;
    map_T_odom_ = Pose2{t.transform.translation.x, t.transform.translation.y, naoqi::yaw_from_quaternion(q.x, q.y, q.z, q.w)};
    have_map_T_odom_ = true;
  } catch (const tf2::TransformException&) {
  }
  map_T_odom = map_T_odom_;
  return have_map_T_odom_;
}

bool WalkmateNode::step_cycle(std::int64_t cycle, bool hold_for_unstamped) {
  const double now = clock_->cycle_time(cycle);
  Pose2 map_T_odom;
  const bool have_loc = localisation(map_T_odom);
  if (!started_) {
    // The map, the route and the localisation carry no stamp the cycle could wait for: on a
    // replayed clock the first cycle waits for them, so that the walk starts where it was
    // recorded however late they arrive; the stamped sources decide which cycle is the first.
    std::string unstamped;
    auto note = [](std::string& list, const std::string& what) { list += (list.empty() ? "" : ", ") + what; };
    if (!have_loc) note(unstamped, "TF " + map_frame_ + " -> " + odom_frame_);
    if (!map_ || !controller_) note(unstamped, "/map");
    if (require_route_ && !have_route_) note(unstamped, "~route");
    if (!unstamped.empty() && hold_for_unstamped) {
      ROS_WARN_STREAM_THROTTLE(5.0, "walkmate: waiting for: " << unstamped);
      return false;
    }
    std::string missing = inputs_->missing(now);
    if (!unstamped.empty()) note(missing, unstamped);
    if (!missing.empty()) {
      publish_waiting(missing, clock_->cycle_ns(cycle));
      return true;
    }
    started_ = true;
    ROS_INFO_STREAM("walkmate: every input heard from; stepping at " << file_config_.planner.control.rate_hz << " Hz");
  }
  inputs_->assemble(now, map_T_odom, have_loc, in_);
  controller_->step(in_, out_);
  publish(out_, clock_->cycle_ns(cycle));
  return true;
}

void WalkmateNode::publish(const StepOutput& out, std::int64_t cycle_ns) {
  const ros::Time stamp = rosmsg::from_ns(cycle_ns);
  geometry_msgs::Twist twist;
  twist.linear.x = out.command.vx;
  twist.linear.y = out.command.vy;
  twist.angular.z = out.command.omega;
  cmd_vel_.publish(twist);
  geometry_msgs::TwistStamped stamped;
  stamped.header.stamp = stamp;
  stamped.header.frame_id = base_frame_;
  stamped.twist = twist;
  cmd_stamped_.publish(stamped);

  naoqi::StatusReport report = naoqi::status_report(out, options_.mode);
  if (inputs_->dropped() > 0) report.values.emplace_back("dropped_messages", std::to_string(inputs_->dropped()));
  if (skipped_cycles_ > 0) report.values.emplace_back("skipped_cycles", std::to_string(skipped_cycles_));
  diagnostic_msgs::DiagnosticStatus st = rosmsg::to_ros(report, "walkmate: control");
  status_.publish(st);
  diagnostic_msgs::DiagnosticArray diag;
  diag.header.stamp = stamp;
  diag.status.push_back(st);
  diagnostics_.publish(diag);

  std_msgs::Float64 f;
  f.data = out.compliance;
  compliance_.publish(f);
  f.data = out.push_force_n;
  push_.publish(f);
  geometry_msgs::TwistStamped intent;
  intent.header = stamped.header;
  intent.twist.linear.x = out.intent.vx;
  intent.twist.linear.y = out.intent.vy;
  intent.twist.angular.z = out.intent.omega;
  intent_.publish(intent);
  // The corridor and the markers at 5 Hz: enough for RViz, and no load on every cycle.
  if ((cycle_ns / clock_->period_ns()) % 10 == 0) publish_visuals(out, stamp);
}

void WalkmateNode::publish_waiting(const std::string& missing, std::int64_t cycle_ns) {
  cmd_vel_.publish(geometry_msgs::Twist{});
  geometry_msgs::TwistStamped stamped;
  stamped.header.stamp = rosmsg::from_ns(cycle_ns);
  stamped.header.frame_id = base_frame_;
  cmd_stamped_.publish(stamped);
  diagnostic_msgs::DiagnosticStatus st;
  st.name = "walkmate: control";
  st.hardware_id = "walkmate";
  st.level = diagnostic_msgs::DiagnosticStatus::ERROR;
  st.message = "waiting for: " + missing + " (the robot holds still)";
  diagnostic_msgs::KeyValue kv;
  kv.key = "status";
  kv.value = "waiting_for_inputs";
  st.values.push_back(kv);
  status_.publish(st);
  if ((cycle_ns / clock_->period_ns()) % 50 == 0) {
    ROS_WARN_STREAM_THROTTLE(5.0, "walkmate: " << st.message);
    diagnostic_msgs::DiagnosticArray diag;
    diag.header.stamp = rosmsg::from_ns(cycle_ns);
    diag.status.push_back(st);
    diagnostics_.publish(diag);
  }
}

void WalkmateNode::publish_visuals(const StepOutput& out, const ros::Time& stamp) {
  nav_msgs::Path path;
  path.header.stamp = stamp;
  path.header.frame_id = map_frame_;
  for (const Pose2& p : naoqi::corridor_poses(controller_ ? controller_->corridor() : Corridor{})) {
    geometry_msgs::PoseStamped ps;
    ps.header = path.header;
    ps.pose.position.x = p.x;
    ps.pose.position.y = p.y;
    const auto q = naoqi::quaternion_from_yaw(p.yaw);
    ps.pose.orientation.z = q[2];
    ps.pose.orientation.w = q[3];
    path.poses.push_back(ps);
  }
  corridor_.publish(path);

  visualization_msgs::MarkerArray markers;
  visualization_msgs::Marker footprint;
  footprint.header.stamp = stamp;
  footprint.header.frame_id = base_frame_;
  footprint.ns = "footprint";
  footprint.type = visualization_msgs::Marker::LINE_STRIP;
  footprint.scale.x = 0.02;
  footprint.color.r = 0.2f;
  footprint.color.g = 0.6f;
  footprint.color.b = 1.0f;
  footprint.color.a = 1.0f;
  footprint.pose.orientation.w = 1.0;
  for (const Vec2& v : config_.footprint.vertices) {
    geometry_msgs::Point p;
    p.x = v.x;
    p.y = v.y;
    footprint.points.push_back(p);
  }
  if (!footprint.points.empty()) footprint.points.push_back(footprint.points.front());
  markers.markers.push_back(footprint);

  visualization_msgs::Marker clearance = footprint;
  clearance.ns = "clearance";
  clearance.type = visualization_msgs::Marker::ARROW;
  clearance.points.clear();
  geometry_msgs::Point a, b;
  b.x = out.obstacle_direction.x * out.clearance_m;
  b.y = out.obstacle_direction.y * out.clearance_m;
  clearance.points = {a, b};
  clearance.scale.x = 0.02;
  clearance.scale.y = 0.05;
  clearance.scale.z = 0.05;
  // Red near the obstacle (low compliance), green in the open.
  clearance.color.r = static_cast<float>(1.0 - out.compliance);
  clearance.color.g = static_cast<float>(out.compliance);
  clearance.color.b = 0.0f;
  markers.markers.push_back(clearance);

  visualization_msgs::Marker person;
  person.header.stamp = stamp;
  person.header.frame_id = map_frame_;
  person.ns = "followed_person";
  person.type = visualization_msgs::Marker::CYLINDER;
  person.action = out.followed_person.tracking ? visualization_msgs::Marker::ADD : visualization_msgs::Marker::DELETE;
  person.pose.position.x = out.followed_person.position.x;
  person.pose.position.y = out.followed_person.position.y;
  person.pose.position.z = 0.85;
  person.pose.orientation.w = 1.0;
  person.scale.x = person.scale.y = 0.5;
  person.scale.z = 1.7;
  person.color.r = 1.0f;
  person.color.g = 0.6f;
  person.color.a = 0.6f;
  markers.markers.push_back(person);
  markers_.publish(markers);
}

int WalkmateNode::run() {
  const std::int64_t delay_ns = static_cast<std::int64_t>(step_delay_s_ * 1e9);
  const bool sim_time = ros::Time::isSimTime();
  ros::CallbackQueue* queue = ros::getGlobalCallbackQueue();
  while (ros::ok()) {
    queue->callAvailable(ros::WallDuration(0.001));
    const ros::Time now = ros::Time::now();
    if (now.isZero()) continue;  // a simulated clock that has not started
    const std::int64_t now_ns = rosmsg::to_ns(now);
    if (!clock_->has_epoch()) clock_->start(now_ns - delay_ns);
    const std::int64_t target = clock_->cycle_at(now_ns - delay_ns);
    if (!have_last_cycle_) {
      last_cycle_ = target - 1;
      have_last_cycle_ = true;
    }
    if (target <= last_cycle_) continue;
    if (sim_time) {
      for (std::int64_t c = last_cycle_ + 1; c <= target && ros::ok(); ++c) {
        // Catching up (after a long callback such as configuring on /map): first take in what
        // arrived meanwhile, so that every cycle sees the messages stamped before it.
        queue->callAvailable(ros::WallDuration(0));
        if (!step_cycle(c, true)) break;
        last_cycle_ = c;
      }
    } else {
      skipped_cycles_ += static_cast<std::size_t>(target - last_cycle_ - 1);
      step_cycle(target, false);
      last_cycle_ = target;
    }
  }
  return 0;
}

}  // namespace walkmate::rosnode

int main(int argc, char** argv) {
  ros::init(argc, argv, "walkmate");
  try {
    walkmate::rosnode::WalkmateNode node(ros::NodeHandle(), ros::NodeHandle("~"));
    return node.run();
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM("walkmate: " << e.what());
    return 2;
  }
}
