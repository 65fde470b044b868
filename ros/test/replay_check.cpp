// ros_replay_check: watches the node while a recorded walk is replayed through it (run by
// run_replay_test.sh, which starts roscore, the launch file and rosbag play) and checks:
//   equivalence  every recorded cycle's /cmd_vel matches the in-process step's command (the
//                bag's /walkmate/reference/) within --tolerance, and the statuses are the same;
//   stale        the lasers stop at --stale-from (the bag was cut there): the node reports
//                input_stale_laser within the laser timeout plus a laser period and two cycles,
//                its command never speeds up after that and reaches zero, and stays stopped;
//   wallclock    no inputs, the wall clock (the robot before naoqi_driver is up): /cmd_vel holds
//                zero at 50 Hz, the status names the missing topics, ~lock answers;
//   services     the therapist's services: lock stops the walk (status locked, zero command),
//                unlock resumes it, reset_latch answers, designate_nearest refuses in assisted
//                mode.
// Exit status 0 when every check holds, 1 when one fails (each failure printed), 2 on misuse.
#include <geometry_msgs/Twist.h>
#include <geometry_msgs/TwistStamped.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <diagnostic_msgs/DiagnosticStatus.h>
#include <ros/ros.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <std_srvs/SetBool.h>
#include <std_srvs/Trigger.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace {

struct Cycle {
  double vx = 0.0, vy = 0.0, omega = 0.0;
  std::string status;
  std::string evaluations;  // the blend's solver evaluations that cycle
};

std::string value_of(const diagnostic_msgs::DiagnosticStatus& st, const char* key) {
  for (const auto& kv : st.values) {
    if (kv.key == key) return kv.value;
  }
  return "?";
}
std::string status_of(const diagnostic_msgs::DiagnosticStatus& st) { return value_of(st, "status"); }

struct Observed {
  std::mutex mutex;
  std::vector<std::pair<std::int64_t, Cycle>> stamped;  // cmd_vel_stamped + the status published with it
  std::vector<geometry_msgs::Twist> plain;              // /cmd_vel
  std::map<std::int64_t, std::pair<std::string, std::string>> statuses;  // /diagnostics: status, evaluations by cycle
};

int failures = 0;
void fail(const std::string& what) {
  std::printf("FAIL: %s\n", what.c_str());
  ++failures;
}

double speed(const Cycle& c) { return std::hypot(c.vx, c.vy); }

/// The robot's case: the node on the wall clock with none of its inputs publishing. It must hold
/// still at 50 Hz, say what it waits for, and answer the therapist.
int check_wall_clock(double timeout) {
  ros::NodeHandle nh;
  std::mutex mutex;
  std::vector<geometry_msgs::Twist> commands;
  std::string waiting;
  ros::Subscriber cmd = nh.subscribe<geometry_msgs::Twist>("/cmd_vel", 1000, [&](const geometry_msgs::Twist::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex);
    commands.push_back(*m);
  });
  ros::Subscriber status = nh.subscribe<diagnostic_msgs::DiagnosticStatus>("/walkmate/status", 1000,
      [&](const diagnostic_msgs::DiagnosticStatus::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(mutex);
        if (status_of(*m) == "waiting_for_inputs") waiting = m->message;
      });
  ros::AsyncSpinner spinner(1);
  spinner.start();
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout);
  while (ros::WallTime::now() < deadline && (cmd.getNumPublishers() == 0 || status.getNumPublishers() == 0)) {
    ros::WallDuration(0.05).sleep();
  }
  ros::WallDuration(1.0).sleep();  // the connections settle
  std::size_t before = 0;
  {
    std::lock_guard<std::mutex> lock(mutex);
    before = commands.size();
  }
  ros::WallDuration(4.0).sleep();
  std_srvs::SetBool unlock;
  unlock.request.data = false;
  const bool unlocked = ros::service::call("/walkmate/lock", unlock) && unlock.response.success;
  spinner.stop();
  std::lock_guard<std::mutex> lock(mutex);
  const double rate = static_cast<double>(commands.size() - before) / 4.0;
  bool all_zero = true;
  for (const auto& c : commands) all_zero = all_zero && c.linear.x == 0.0 && c.linear.y == 0.0 && c.angular.z == 0.0;
  std::printf("wallclock: /cmd_vel at %.1f Hz, all zero: %s; status: %s\n", rate, all_zero ? "yes" : "no", waiting.c_str());
  if (rate < 40.0 || rate > 60.0) fail("/cmd_vel at " + std::to_string(rate) + " Hz on the wall clock, expected 50");
  if (!all_zero) fail("a command other than zero without inputs");
  if (waiting.find("joint_states") == std::string::npos || waiting.find("laser_front") == std::string::npos) {
    fail("the waiting status does not name the missing topics: '" + waiting + "'");
  }
  if (!unlocked) fail("~lock(false) failed");
  std::printf("%s\n", failures == 0 ? "PASS" : "FAILED");
  return failures == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "walkmate_replay_check", ros::init_options::AnonymousName);
  std::string bag_path, mode = "equivalence";
  double tolerance = 1e-6, stale_from = -1.0, timeout = 120.0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--bag") bag_path = v;
    else if (k == "--mode") mode = v;
    else if (k == "--tolerance") tolerance = std::stod(v);
    else if (k == "--stale-from") stale_from = std::stod(v);
    else if (k == "--timeout") timeout = std::stod(v);
    else {
      std::fprintf(stderr, "usage: %s --bag BAG [--mode equivalence|stale|services] [--tolerance X] [--stale-from T] [--timeout S]\n", argv[0]);
      return 2;
    }
  }
  if (mode == "wallclock") return check_wall_clock(timeout);
  if (bag_path.empty()) {
    std::fprintf(stderr, "--bag is required\n");
    return 2;
  }

  // The in-process step's answers, by cycle stamp.
  std::map<std::int64_t, Cycle> reference;
  {
    rosbag::Bag bag(bag_path, rosbag::bagmode::Read);
    rosbag::View view(bag, rosbag::TopicQuery(std::vector<std::string>{"/walkmate/reference/cmd_vel_stamped", "/walkmate/reference/status"}));
    for (const rosbag::MessageInstance& m : view) {
      if (auto c = m.instantiate<geometry_msgs::TwistStamped>()) {
        Cycle& r = reference[static_cast<std::int64_t>(c->header.stamp.toNSec())];
        r.vx = c->twist.linear.x;
        r.vy = c->twist.linear.y;
        r.omega = c->twist.angular.z;
      } else if (auto s = m.instantiate<diagnostic_msgs::DiagnosticStatus>()) {
        Cycle& r = reference[static_cast<std::int64_t>(m.getTime().toNSec())];
        r.status = status_of(*s);
        r.evaluations = value_of(*s, "solver_evaluations");
      }
    }
  }
  if (reference.empty()) {
    std::fprintf(stderr, "%s: no /walkmate/reference/ messages (write it with walkmate-bench run --bag)\n", bag_path.c_str());
    return 2;
  }
  const std::int64_t first_ns = reference.begin()->first, last_ns = reference.rbegin()->first;

  ros::NodeHandle nh;
  Observed obs;
  auto on_status = [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(obs.mutex);
    for (const auto& st : m->status) {
      if (st.name == "walkmate: control") {
        obs.statuses[static_cast<std::int64_t>(m->header.stamp.toNSec())] = {status_of(st), value_of(st, "solver_evaluations")};
      }
    }
  };
  auto on_stamped = [&](const geometry_msgs::TwistStamped::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(obs.mutex);
    Cycle c{m->twist.linear.x, m->twist.linear.y, m->twist.angular.z, "", ""};
    obs.stamped.emplace_back(static_cast<std::int64_t>(m->header.stamp.toNSec()), c);
  };
  auto on_plain = [&](const geometry_msgs::Twist::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(obs.mutex);
    obs.plain.push_back(*m);
  };
  ros::Subscriber s1 = nh.subscribe<diagnostic_msgs::DiagnosticArray>("/diagnostics", 100000, on_status);
  ros::Subscriber s2 = nh.subscribe<geometry_msgs::TwistStamped>("/walkmate/cmd_vel_stamped", 100000, on_stamped);
  ros::Subscriber s3 = nh.subscribe<geometry_msgs::Twist>("/cmd_vel", 100000, on_plain);
  ros::AsyncSpinner spinner(2);
  spinner.start();

  // Services are called during the walk, at bag times (ROS time follows the bag's /clock).
  bool locked_seen = false, unlocked_after = false;
  std::int64_t lock_ns = 0, unlock_ns = 0;
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout);
  enum class Phase { before_lock, locked, unlocked, done } phase = Phase::before_lock;
  while (ros::ok() && ros::WallTime::now() < deadline) {
    ros::WallDuration(0.01).sleep();
    std::int64_t newest = 0;
    {
      std::lock_guard<std::mutex> lock(obs.mutex);
      if (!obs.stamped.empty()) newest = obs.stamped.back().first;
    }
    if (mode == "services" && newest > 0) {
      const double t = static_cast<double>(newest - first_ns) * 1e-9;
      if (phase == Phase::before_lock && t >= 6.0) {
        std_srvs::SetBool srv;
        srv.request.data = true;
        if (!ros::service::call("/walkmate/lock", srv) || !srv.response.success) fail("~lock(true) failed");
        lock_ns = newest;
        phase = Phase::locked;
      } else if (phase == Phase::locked && t >= 11.0) {
        std_srvs::SetBool srv;
        srv.request.data = false;
        if (!ros::service::call("/walkmate/lock", srv) || !srv.response.success) fail("~lock(false) failed");
        unlock_ns = newest;
        std_srvs::Trigger reset;
        if (!ros::service::call("/walkmate/reset_latch", reset)) fail("~reset_latch: no answer");
        else if (!reset.response.success) fail("~reset_latch: no bumper is pressed, yet: " + reset.response.message);
        std_srvs::Trigger designate;
        if (!ros::service::call("/walkmate/designate_nearest", designate)) fail("~designate_nearest: no answer");
        else if (designate.response.success) fail("~designate_nearest succeeded in assisted mode");
        else std::printf("designate_nearest in assisted mode: %s\n", designate.response.message.c_str());
        phase = Phase::unlocked;
      }
    }
    // Done once the node has stepped to within half a second of the recording's end (the last
    // cycles lie inside the node's step delay when the bag stops).
    if (newest >= last_ns - 500000000LL) break;
  }
  spinner.stop();

  std::lock_guard<std::mutex> lock(obs.mutex);
  for (auto& [ns, c] : obs.stamped) {
    const auto it = obs.statuses.find(ns);
    c.status = it == obs.statuses.end() ? "(none)" : it->second.first;
    c.evaluations = it == obs.statuses.end() ? "?" : it->second.second;
  }
  // /cmd_vel carries the same sequence as the stamped copy (the two subscriptions may have
  // connected a message or two apart).
  {
    bool aligned = false;
    for (int k = -5; k <= 5 && !aligned; ++k) {
      std::size_t overlap = 0;
      bool same = true;
      for (std::size_t i = 0; i < obs.plain.size() && same; ++i) {
        const long j = static_cast<long>(i) + k;
        if (j < 0 || j >= static_cast<long>(obs.stamped.size())) continue;
        const Cycle& c = obs.stamped[static_cast<std::size_t>(j)].second;
        same = obs.plain[i].linear.x == c.vx && obs.plain[i].linear.y == c.vy && obs.plain[i].angular.z == c.omega;
        ++overlap;
      }
      aligned = same && overlap + 10 >= obs.stamped.size();
    }
    if (!aligned) fail("/cmd_vel (" + std::to_string(obs.plain.size()) + " messages) is not the sequence of cmd_vel_stamped (" +
                       std::to_string(obs.stamped.size()) + ")");
  }
  std::map<std::int64_t, Cycle> node;
  for (const auto& [ns, c] : obs.stamped) {
    if (node.count(ns)) fail("cycle " + std::to_string(ns) + " published twice");
    node[ns] = c;
  }
  if (node.empty()) {
    fail("the node published no command");
    return 1;
  }

  // The recorded cycles the node stepped: every one from the first to the node's last.
  const std::int64_t node_last = node.rbegin()->first;
  std::size_t compared = 0, missing = 0, status_mismatch = 0, exact = 0;
  double max_diff = 0.0;
  std::int64_t first_diff_ns = 0;
  int printed_diffs = 0;
  const double stale_from_ns = stale_from >= 0.0 ? static_cast<double>(first_ns) + stale_from * 1e9 : 1e30;
  std::int64_t first_stale_ns = 0;
  for (const auto& [ns, ref] : reference) {
    if (ns > node_last) break;
    const auto it = node.find(ns);
    if (it == node.end()) {
      ++missing;
      continue;
    }
    const Cycle& got = it->second;
    if (got.status == "input_stale_laser" && first_stale_ns == 0) first_stale_ns = ns;
    const bool comparable = mode == "equivalence" || (mode == "stale" && static_cast<double>(ns) < stale_from_ns) ||
                            (mode == "services" && (lock_ns == 0 || ns < lock_ns));
    if (!comparable) continue;
    ++compared;
    if (got.vx == ref.vx && got.vy == ref.vy && got.omega == ref.omega) ++exact;
    const double d = std::max({std::fabs(got.vx - ref.vx), std::fabs(got.vy - ref.vy), std::fabs(got.omega - ref.omega)});
    if (d > tolerance && printed_diffs < 5) {
      std::printf("t = %.2f s: node (%.6f, %.6f, %.6f) after %s solver evaluations, in-process (%.6f, %.6f, %.6f) after %s\n",
                  static_cast<double>(ns - first_ns) * 1e-9, got.vx, got.vy, got.omega, got.evaluations.c_str(), ref.vx, ref.vy,
                  ref.omega, ref.evaluations.c_str());
      ++printed_diffs;
    }
    if (d > max_diff) {
      if (max_diff <= tolerance && d > tolerance) first_diff_ns = ns;
      max_diff = d;
    }
    if (got.status != "(none)" && got.status != ref.status) {
      if (status_mismatch == 0) {
        std::printf("first status difference at t = %.2f s: node %s, in-process %s\n",
                    static_cast<double>(ns - first_ns) * 1e-9, got.status.c_str(), ref.status.c_str());
      }
      ++status_mismatch;
    }
  }
  const double covered_s = static_cast<double>(node_last - first_ns) * 1e-9;
  std::printf("%s: %zu cycles compared (%.2f s of %.2f s), %zu missing, max |command difference| %.3g (tolerance %.3g), %zu status differences\n",
              mode.c_str(), compared, covered_s, static_cast<double>(last_ns - first_ns) * 1e-9, missing, max_diff, tolerance,
              status_mismatch);
  if (missing > 0) fail(std::to_string(missing) + " recorded cycles the node did not step");
  if (compared < 100) fail("fewer than 100 cycles compared");
  if (max_diff > tolerance) {
    fail("command differs by " + std::to_string(max_diff) + " (first beyond tolerance at t = " +
         std::to_string(static_cast<double>(first_diff_ns - first_ns) * 1e-9) + " s)");
  }
  // The blend's solver has a 2 ms wall-clock budget (BlendConfig::max_time_s): a cycle where it
  // runs out in one run and not in the other gives a slightly different command, and the
  // commands stay within the tolerance after that; a status may differ on a cycle or two.
  std::printf("%zu of %zu cycles bit-identical\n", exact, compared);
  if (static_cast<double>(status_mismatch) > 0.01 * static_cast<double>(compared)) {
    fail(std::to_string(status_mismatch) + " cycles with another status than the in-process step (more than 1 %)");
  }
  if (mode == "equivalence" && covered_s < static_cast<double>(last_ns - first_ns) * 1e-9 - 1.0) {
    fail("the node stopped stepping more than 1 s before the recording's end");
  }

  if (mode == "stale") {
    // Laser timeout 0.5 s; the last frame of a laser came up to one period (0.15 s) before the cut.
    if (first_stale_ns == 0) {
      fail("no input_stale_laser after the lasers stopped");
    } else {
      const double after = (static_cast<double>(first_stale_ns) - stale_from_ns) * 1e-9;
      std::printf("stale: input_stale_laser %.2f s after the lasers stopped\n", after);
      if (after > 0.5 + 0.02 * 2 || after < 0.5 - 0.16) fail("input_stale_laser " + std::to_string(after) + " s after the cut");
      double prev_speed = 1e9, last_speed = 1e9;
      std::int64_t zero_ns = 0;
      for (auto it = node.find(first_stale_ns); it != node.end(); ++it) {
        const double v = speed(it->second);
        if (v > prev_speed + 1e-9) {
          fail("the command sped up during the stop at t = " + std::to_string(static_cast<double>(it->first - first_ns) * 1e-9));
          break;
        }
        // "(none)": no /diagnostics message matched this cycle (as in the comparison above, not a
        // status of the node's; it happens on the recording's last cycles).
        if (it->second.status != "input_stale_laser" && it->second.status != "(none)") {
          fail("status " + it->second.status + " after the lasers stopped, at t = " +
               std::to_string(static_cast<double>(it->first - first_ns) * 1e-9));
          break;
        }
        if (v == 0.0 && it->second.omega == 0.0 && zero_ns == 0) zero_ns = it->first;
        prev_speed = last_speed = v;
      }
      if (zero_ns == 0) fail("the base never came to a stop (last speed " + std::to_string(last_speed) + " m/s)");
      else std::printf("stale: stopped %.2f s after the status turned stale\n", static_cast<double>(zero_ns - first_stale_ns) * 1e-9);
    }
  }

  if (mode == "services") {
    if (lock_ns == 0 || unlock_ns == 0) {
      fail("the walk ended before the services were called");
    } else {
      std::int64_t zero_ns = 0;
      for (auto it = node.upper_bound(lock_ns); it != node.end() && it->first < unlock_ns; ++it) {
        if (it->second.status == "locked") locked_seen = true;
        if (locked_seen && speed(it->second) == 0.0 && it->second.omega == 0.0 && zero_ns == 0) zero_ns = it->first;
      }
      for (auto it = node.upper_bound(unlock_ns + 200000000LL); it != node.end(); ++it) {
        if (it->second.status != "locked") unlocked_after = true;
      }
      if (!locked_seen) fail("no 'locked' status after ~lock(true)");
      if (zero_ns == 0) fail("the command did not reach zero while locked");
      else std::printf("services: stopped %.2f s after ~lock(true)\n", static_cast<double>(zero_ns - lock_ns) * 1e-9);
      if (!unlocked_after) fail("still 'locked' after ~lock(false)");
    }
  }
  std::printf("%s\n", failures == 0 ? "PASS" : "FAILED");
  return failures == 0 ? 0 : 1;
}
