// The fault scenarios of the default suite (maps/scenarios/fault_*.yaml) through the full
// simulator with the shared controller: no collision under any fault; when a source goes stale
// or missing, the stop ramp (deceleration at max_accel, from the command being executed) starts
// within two control cycles of the moment its timeout elapses, holds while the data is missing,
// and the walk resumes once the data is back. Timings are read from the run's records: the
// probe saw the exact stamps the controller was given.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>

#include "reliability/run_helpers.hpp"

using namespace walkmate;
using namespace walkmate::reliability;

namespace {

// Each scenario runs once per test binary; several tests read the same run.
const ProbedRun& run_of(const std::string& name) {
  static std::map<std::string, ProbedRun> runs;
  auto it = runs.find(name);
  // The planner's map set-up gets the wall-clock time it would have on the robot.
  const auto real_time_start = [](ProbeController& p) { p.pace_until_planner_ready(0.02, 20.0); };
  if (it == runs.end()) it = runs.emplace(name, run_probed(suite_scenario(name), "blend", real_time_start)).first;
  return it->second;
}

struct StopTiming {
  std::size_t fault_k = 0;    ///< first cycle the source is stale (its timeout has elapsed)
  std::size_t stop_k = 0;     ///< first cycle the controller reports the fault
  std::size_t back_k = 0;     ///< first cycle the source is fresh again
  double speed_before = 0.0;  ///< command speed the cycle before the stop (m/s)
  double resume_s = -1.0;     ///< from back_k until the command exceeds 0.05 m/s again
};

// Checks the stop ramp from stop_k: each cycle the commanded planar speed falls by exactly
// max_accel * dt (never faster: a person leans on the robot) until zero, then stays zero until
// back_k. Returns the number of ramp cycles.
int check_ramp(const ProbedRun& r, std::size_t stop_k, std::size_t back_k, Status expected) {
  const double dv = r.scenario.limits.max_accel * r.config.dt;
  const auto& steps = r.log.steps;
  int ramp = 0;
  for (std::size_t k = stop_k; k < back_k; ++k) {
    EXPECT_EQ(steps[k].status, expected) << "t = " << steps[k].t;
    const double prev = planar_speed(steps[k - 1].command), now = planar_speed(steps[k].command);
    EXPECT_NEAR(now, std::max(0.0, prev - dv), 1e-6) << "t = " << steps[k].t << ": not the decelerating stop";
    if (now > 0.0) ++ramp;
  }
  return ramp;
}

void check_resume(const ProbedRun& r, StopTiming& st, Status fault) {
  const auto& steps = r.log.steps;
  ASSERT_LT(st.back_k, steps.size()) << "the data never came back";
  EXPECT_NE(steps[st.back_k].status, fault) << "the fault must clear on the first fresh cycle";
  for (std::size_t k = st.back_k; k < steps.size(); ++k) {
    if (planar_speed(steps[k].command) > 0.05) {
      st.resume_s = steps[k].t - steps[st.back_k].t;
      break;
    }
  }
  EXPECT_GE(st.resume_s, 0.0) << "the walk never resumed";
  EXPECT_LT(st.resume_s, 3.0) << "the walk must resume promptly once the data is back";
}

StopTiming laser_timeout(const std::string& scenario, const std::string& laser) {
  const ProbedRun& r = run_of(scenario);
  const auto& steps = r.log.steps;
  const auto& rec = r.probe->records();
  std::size_t li = 0;
  while (li < r.config.layout.lasers.size() && r.config.layout.lasers[li].name != laser) ++li;
  EXPECT_LT(li, r.config.layout.lasers.size());
  const double timeout = SourceTimeouts{}.laser_s;
  StopTiming st;
  st.fault_k = st.stop_k = st.back_k = steps.size();
  for (std::size_t k = 1; k < rec.size(); ++k) {
    const bool stale = rec[k].now - rec[k].laser_stamp[li] > timeout;
    if (stale && st.fault_k == steps.size()) st.fault_k = k;
    if (st.fault_k < steps.size() && !stale) {
      st.back_k = k;
      break;
    }
  }
  for (std::size_t k = 1; k < steps.size(); ++k) {
    if (steps[k].status == Status::input_stale_laser) {
      st.stop_k = k;
      break;
    }
  }
  return st;
}

void expect_stop_and_resume(const std::string& scenario, StopTiming st, Status fault) {
  const ProbedRun& r = run_of(scenario);
  const auto& steps = r.log.steps;
  ASSERT_LT(st.fault_k, steps.size()) << "the fault never made the source stale";
  ASSERT_LT(st.stop_k, steps.size()) << "the controller never reported " << to_string(fault);
  EXPECT_GE(st.stop_k, st.fault_k) << "reported before the timeout elapsed";
  EXPECT_LE(st.stop_k, st.fault_k + 1) << "the stop must start within two cycles of the timeout";
  st.speed_before = planar_speed(steps[st.stop_k - 1].command);
  EXPECT_GT(st.speed_before, 0.1) << "the robot should be walking when the fault hits";
  const int ramp = check_ramp(r, st.stop_k, st.back_k, fault);
  const double expected_ramp = st.speed_before / (r.scenario.limits.max_accel * r.config.dt);
  EXPECT_NEAR(ramp, expected_ramp, 1.5);
  check_resume(r, st, fault);
  EXPECT_EQ(r.log.collisions, 0);
  std::cout << scenario << ": timeout elapsed t = " << steps[st.fault_k].t << " s, stop reported t = "
            << steps[st.stop_k].t << " s (" << st.stop_k - st.fault_k << " cycle(s) later), ramp from "
            << st.speed_before << " m/s over " << ramp << " cycles, data back t = " << steps[st.back_k].t
            << " s, walking again " << st.resume_s << " s later; collisions " << r.log.collisions << "\n";
}

}  // namespace

// One test per fault file of the suite (each its own CTest test, so each stays short).
std::vector<std::string> fault_files() {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(std::string(WALKMATE_MAPS_DIR) + "/scenarios")) {
    const std::string stem = e.path().stem().string();
    if (stem.rfind("fault_", 0) == 0 && e.path().extension() == ".yaml") names.push_back(stem);
  }
  std::sort(names.begin(), names.end());
  return names;
}

class FaultFile : public ::testing::TestWithParam<std::string> {};

TEST_P(FaultFile, RunsWithoutCollisionAndMeetsItsExpect) {
  const std::string stem = GetParam();
  const ProbedRun& r = run_of(stem);
  EXPECT_EQ(r.log.collisions, 0) << stem;
  EXPECT_TRUE(r.expect_failures.empty()) << stem << ": " << (r.expect_failures.empty() ? "" : r.expect_failures[0]);
  EXPECT_GT(r.metrics.min_clearance_m, 0.0) << stem;
  EXPECT_LE(r.metrics.max_speed_mps, r.scenario.limits.max_speed + 1e-9) << stem;
  EXPECT_LE(r.metrics.max_accel_mps2, r.scenario.limits.max_accel + 1e-6) << stem;
  std::cout << stem << ": success " << r.metrics.success << ", collisions " << r.metrics.collisions
            << ", min clearance " << r.metrics.min_clearance_m << " m, time " << r.metrics.time_s << " s, path "
            << r.metrics.path_length_m << " m, agreement " << r.metrics.agreement << ", statuses:";
  for (const auto& [name, n] : r.metrics.statuses) std::cout << " " << name << "=" << n;
  std::map<std::string, int> planner;
  for (const ProbeRecord& p : r.probe->records()) ++planner[to_string(p.planner_status)];
  std::cout << "; planner ready at t = " << r.probe->planner_ready_at() << " s; planner:";
  for (const auto& [name, n] : planner) std::cout << " " << name << "=" << n;
  std::cout << "\n";
}

INSTANTIATE_TEST_SUITE_P(Suite, FaultFile, ::testing::ValuesIn(fault_files()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

TEST(FaultScenarios, TheSuiteHasEveryFaultKind) {
  const std::vector<std::string> files = fault_files();
  for (const char* f : {"fault_laser_dropout", "fault_laser_stale", "fault_sonar_ghost", "fault_range_noise",
                        "fault_joints_freeze", "fault_no_path"}) {
    EXPECT_NE(std::find(files.begin(), files.end(), f), files.end()) << f;
  }
}

TEST(FaultScenarios, LaserDropoutStopsWithinTwoCyclesAndResumes) {
  expect_stop_and_resume("fault_laser_dropout", laser_timeout("fault_laser_dropout", "laser_front"),
                         Status::input_stale_laser);
}

TEST(FaultScenarios, StaleLaserStopsWithinTwoCyclesAndResumes) {
  expect_stop_and_resume("fault_laser_stale", laser_timeout("fault_laser_stale", "laser_left"),
                         Status::input_stale_laser);
}

TEST(FaultScenarios, FrozenJointSensorsStopTheRobotAndTheWalkResumes) {
  const ProbedRun& r = run_of("fault_joints_freeze");
  const auto& rec = r.probe->records();
  const auto& steps = r.log.steps;
  const double frozen_after = SafetyConfig{}.frozen_after_s;
  StopTiming st;
  st.fault_k = st.stop_k = st.back_k = steps.size();
  double last_change = rec.front().joints_stamp;
  for (std::size_t k = 0; k < rec.size(); ++k) {
    if (rec[k].joints_changed) {
      last_change = rec[k].joints_stamp;
      if (st.fault_k < steps.size()) {
        st.back_k = k;
        break;
      }
    }
    if (st.fault_k == steps.size() && rec[k].joints_stamp - last_change >= frozen_after) st.fault_k = k;
  }
  for (std::size_t k = 1; k < steps.size(); ++k) {
    if (steps[k].status == Status::input_frozen_joints) {
      st.stop_k = k;
      break;
    }
  }
  expect_stop_and_resume("fault_joints_freeze", st, Status::input_frozen_joints);
}

TEST(FaultScenarios, NoPathHoldsSafe) {
  const ProbedRun& r = run_of("fault_no_path");
  int no_path = 0, said = 0, silent = 0;
  std::map<std::string, int> planner;
  for (const ProbeRecord& p : r.probe->records()) {
    ++planner[to_string(p.planner_status)];
    const bool none = p.planner_status == Status::planning_no_path || p.planner_status == Status::planning_goal_invalid;
    no_path += none;
    said += p.status == Status::no_corridor;
    // Without a corridor the step must say so, unless something more important is reported.
    silent += none && !p.corridor_valid && p.status == Status::ok;
  }
  EXPECT_GT(no_path, 0) << "the planner should say the route point cannot be reached";
  EXPECT_GT(said, 0) << "the step should tell the therapist there is no way to the route point";
  EXPECT_EQ(silent, 0) << "cycles with no corridor reported as plain ok";
  EXPECT_EQ(r.log.collisions, 0);
  EXPECT_FALSE(r.log.reached_goal);
  EXPECT_GT(r.metrics.min_clearance_m, 0.0);
  EXPECT_LE(r.metrics.max_speed_mps, r.scenario.limits.max_speed + 1e-9);
  std::cout << "fault_no_path: planner no-path/goal-invalid cycles " << no_path << " of " << r.probe->records().size()
            << ", min clearance " << r.metrics.min_clearance_m << " m, path " << r.metrics.path_length_m << " m; planner:";
  for (const auto& [name, n] : planner) std::cout << " " << name << "=" << n;
  std::cout << "\n";
}
