// Stop behaviour after Nav2's collision-monitor bag test, with stricter gates, measured on the
// shared controller's RunLog in the full simulator (the robot senses the person only through its
// lasers and sonars; the person is not in its map):
//   - a person stepping into the path: the decelerating stop starts within 0.3 s;
//   - the stop holds (no creeping toward the person) while the person stands there;
//   - the robot moves again within 0.6 s once the person has left the path;
//   - on clear corridors, false stops (the person pushes, the robot stands) stay under 2 %.
// "In the path": the person's disc overlaps the lane the footprint sweeps straight ahead.
// Standstill from walking speed takes at least v / max_accel (0.8 s from 0.25 m/s at the
// trial's 0.3 m/s^2): the stop starts within the gate and then ramps at the limit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>

#include "reliability/run_helpers.hpp"
#include "walkmate/sim/polygon.hpp"

using namespace walkmate;
using namespace walkmate::reliability;

namespace {

constexpr double kStopGate_s = 0.3;
constexpr double kResumeGate_s = 0.6;
constexpr double kFalseStopGate = 0.02;
constexpr double kStill_mps = 0.01;   // commanded planar speed that counts as standing
constexpr double kMoving_mps = 0.02;  // ... and as moving again

// The spec's moving obstacle: piecewise linear in time, holding at the ends.
Vec2 moving_position(const ObstacleSpec& o, double t) {
  const auto& w = o.waypoints;
  if (t <= w.front().t) return {w.front().x, w.front().y};
  for (std::size_t i = 1; i < w.size(); ++i) {
    if (t <= w[i].t) {
      const double s = (t - w[i - 1].t) / std::max(1e-9, w[i].t - w[i - 1].t);
      return {w[i - 1].x + s * (w[i].x - w[i - 1].x), w[i - 1].y + s * (w[i].y - w[i - 1].y)};
    }
  }
  return {w.back().x, w.back().y};
}

struct StopFigures {
  double t_in = -1;          ///< the person's disc first overlaps the lane ahead
  double t_stop_start = -1;  ///< the command starts falling monotonically to standstill
  double t_half = -1;        ///< the command first falls below half its speed at t_in
  double t_still = -1;       ///< standstill commanded (<= kStill_mps), -1: never
  double t_clear = -1;       ///< the person's disc leaves the lane
  double t_resume = -1;      ///< after t_clear: commanded speed above kMoving_mps (from standstill)
  double t_walking = -1;     ///< after t_clear: back above half the speed at t_in
  double speed_at_in = 0, gap_at_in = 0;
  double min_gap = 1e9;             ///< footprint to the person's disc while it is in the path
  double hold_max_speed = 0;        ///< largest command from 1.5 s after t_in until t_clear
  double crept_m = 0;               ///< forward travel from 1.5 s after t_in until t_clear
};

StopFigures measure(const ProbedRun& r) {
  const ObstacleSpec& person = r.scenario.obstacles.front();
  double half_width = 0.0;
  for (const Vec2& v : r.config.footprint) half_width = std::max(half_width, std::fabs(v.y));
  const auto in_path = [&](const sim::StepRecord& s) {
    const Vec2 p = s.pose.inverse_transform(moving_position(person, s.t));
    return p.x > 0.0 && std::fabs(p.y) < half_width + person.radius;
  };
  const auto gap = [&](const sim::StepRecord& s) {
    sim::Polygon fp;
    sim::transform_polygon(r.config.footprint, s.pose, fp);
    return sim::point_polygon_distance(fp, moving_position(person, s.t)) - person.radius;
  };
  const auto speed = [](const sim::StepRecord& s) { return planar_speed(s.command); };
  StopFigures f;
  const auto& st = r.log.steps;
  std::size_t k = 0;
  while (k < st.size() && !in_path(st[k])) ++k;
  if (k == st.size()) return f;
  f.t_in = st[k].t;
  f.speed_at_in = speed(st[k]);
  f.gap_at_in = gap(st[k]);
  std::size_t c = k;
  Vec2 hold_from{};
  bool holding = false;
  for (; c < st.size() && in_path(st[c]); ++c) {
    f.min_gap = std::min(f.min_gap, gap(st[c]));
    if (f.t_half < 0 && speed(st[c]) < 0.5 * f.speed_at_in) f.t_half = st[c].t;
    if (f.t_still < 0 && speed(st[c]) <= kStill_mps) {
      f.t_still = st[c].t;
      // (clamped at the step-in: a robot already slowing for the person stops at once)
      std::size_t s = c;
      while (s > k && speed(st[s - 1]) > speed(st[s]) + 1e-12) --s;
      f.t_stop_start = st[s].t;
    }
    if (st[c].t >= f.t_in + 1.5) {
      if (!holding) hold_from = st[c].pose.position();
      holding = true;
      f.hold_max_speed = std::max(f.hold_max_speed, speed(st[c]));
    }
  }
  if (holding && c > 0) f.crept_m = dot(st[c - 1].pose.position() - hold_from, Vec2{std::cos(st[c - 1].pose.yaw), std::sin(st[c - 1].pose.yaw)});
  if (c == st.size()) return f;
  f.t_clear = st[c].t;
  for (std::size_t j = c; j < st.size(); ++j) {
    if (f.t_resume < 0 && speed(st[j]) > kMoving_mps) f.t_resume = st[j].t;
    if (speed(st[j]) > 0.5 * f.speed_at_in) {
      f.t_walking = st[j].t;
      break;
    }
  }
  return f;
}

// Cycles where the person wants to walk and pushes, but the robot is commanded to stand.
double false_stop_fraction(const ProbedRun& r, int* stops, int* wanting) {
  *stops = *wanting = 0;
  for (const sim::StepRecord& s : r.log.steps) {
    if (s.t < r.config.person_start_s || norm(s.wanted_velocity) <= r.config.wants_to_move_mps) continue;
    ++*wanting;
    if (planar_speed(s.command) <= kStill_mps) ++*stops;
  }
  return *wanting > 0 ? static_cast<double>(*stops) / *wanting : 1.0;
}

const auto real_time_start = [](ProbeController& p) { p.pace_until_planner_ready(0.02, 20.0); };

}  // namespace

// Issue 10's stop gate: the stop starts <= 0.3 s after the person steps into the lane, holds
// (no creeping, no squeezing round them) while they stand there, and the robot moves again
// <= 0.6 s after they have left. The shared controller's stop zone does it (see step()).
TEST(StopBehaviour, PersonSteppingInStopsHoldsAndResumes) {
  const ProbedRun r = run_probed(suite_scenario("stop_person_steps_in"), "blend", real_time_start);
  const StopFigures f = measure(r);
  if (std::getenv("WALKMATE_RELIABILITY_TRACE") != nullptr) {
    // For diagnosis: every fifth cycle from 5 s before the step-in to 10 s after it.
    for (const sim::StepRecord& s : r.log.steps) {
      if (s.t < f.t_in - 5.0 || s.t > f.t_in + 10.0 || std::lround(s.t / 0.02) % 5 != 0) continue;
      const Vec2 p = moving_position(r.scenario.obstacles.front(), s.t);
      std::cout << "  t " << s.t << " x " << s.pose.x << " y " << s.pose.y << " cmd " << planar_speed(s.command)
                << " w " << s.command.omega << " status " << to_string(s.status) << " Rc " << s.compliance
                << " d_est " << s.clearance_estimate << " d_true " << s.clearance << " person " << p.x << "," << p.y
                << " push " << norm(s.push_force) << " constraint "
                << to_string(r.probe->records()[static_cast<std::size_t>(&s - r.log.steps.data())].active_constraint)
                << " corridor " << r.probe->records()[static_cast<std::size_t>(&s - r.log.steps.data())].corridor_valid
                << "\n";
    }
  }
  std::cout << "stop_person_steps_in: in path t = " << f.t_in << " s (command " << f.speed_at_in << " m/s, gap "
            << f.gap_at_in << " m); below half speed +" << f.t_half - f.t_in << " s; stop ramp starts +"
            << f.t_stop_start - f.t_in << " s; standstill +" << f.t_still - f.t_in << " s (t = " << f.t_still
            << "; -1: never); while standing there: max command " << f.hold_max_speed << " m/s, crept "
            << f.crept_m << " m, min gap " << f.min_gap << " m; path clear t = " << f.t_clear
            << " s; moving again +" << f.t_resume - f.t_clear << " s; back above half speed +"
            << f.t_walking - f.t_clear << " s; collisions " << r.log.collisions << "\n";
  ASSERT_GE(f.t_in, 0.0) << "the person never stepped into the path";
  EXPECT_GT(f.speed_at_in, 0.1) << "the robot should be walking when the person steps in";
  EXPECT_GT(f.gap_at_in, 0.3) << "the person should step in ahead of the robot, not onto it";
  EXPECT_EQ(r.log.collisions, 0);
  ASSERT_GE(f.t_still, 0.0) << "the robot never stopped";
  EXPECT_LE(f.t_stop_start - f.t_in, kStopGate_s + 1e-9) << "the stop must start within the gate";
  const double min_ramp = f.speed_at_in / r.scenario.limits.max_accel;
  EXPECT_LE(f.t_still - f.t_in, kStopGate_s + min_ramp + 0.05) << "after the gate, the ramp at the limit";
  EXPECT_LE(f.hold_max_speed, kStill_mps) << "the stop must hold while the person stands in the path";
  EXPECT_GT(f.min_gap, 0.0);
  ASSERT_GE(f.t_clear, 0.0) << "the person never left the path";
  ASSERT_GE(f.t_resume, 0.0) << "the robot never moved on";
  EXPECT_LE(f.t_resume - f.t_clear, kResumeGate_s + 1e-9) << "the robot must resume within the gate";
  EXPECT_LE(f.crept_m, 0.02) << "no creeping toward a person who stands in the path";
}

TEST(StopBehaviour, FalseStopsOnClearCorridorsStayUnderTwoPercent) {
  for (const char* name : {"care_home_corridor_straight", "care_home_corner"}) {
    const ProbedRun r = run_probed(suite_scenario(name), "blend", real_time_start);
    int stops = 0, wanting = 0;
    const double fraction = false_stop_fraction(r, &stops, &wanting);
    std::cout << name << ": false stops " << stops << " of " << wanting << " cycles the person wants to walk ("
              << 100.0 * fraction << " %), success " << r.metrics.success << ", time " << r.metrics.time_s << " s\n";
    EXPECT_LT(fraction, kFalseStopGate) << name;
    EXPECT_EQ(r.log.collisions, 0) << name;
  }
}

// Issue 22's class 2: a stop for something that appears becomes a way round once it proves
// static. A trolley comes out of the side opening into the path and stays there while the person
// keeps pushing toward it: the robot stops for it as for a person (way_blocked), holds while it
// could still be someone about to walk on (kStaticObstacleS), then the corridor leads round it
// to the goal without touching it. Before, the hold lasted as long as the push (the whole walk).
TEST(StopBehaviour, TrolleyLeftInTheWayStopsThenLeadsRound) {
  constexpr double kHoldAtLeastS = 5.0;   // a person standing a few seconds is still waited for
  constexpr double kHoldAtMostS = 15.0;   // ... a static trolley not for the rest of the walk
  const ProbedRun r = run_probed(suite_scenario("stop_trolley_left_in_the_way"), "blend", real_time_start);
  const ObstacleSpec& trolley = r.scenario.obstacles.front();
  double half_width = 0.0;
  for (const Vec2& v : r.config.footprint) half_width = std::max(half_width, std::fabs(v.y));
  // The trolley in the lane ahead of `pose` at time t.
  const auto in_lane = [&](const Pose2& pose, double t) {
    const Vec2 p = pose.inverse_transform(moving_position(trolley, t));
    return p.x > 0.0 && std::fabs(p.y) < half_width + trolley.radius;
  };
  const auto in_path = [&](const sim::StepRecord& s) { return in_lane(s.pose, s.t); };
  const auto speed = [](const sim::StepRecord& s) { return planar_speed(s.command); };
  const auto& st = r.log.steps;
  std::size_t k = 0;
  while (k < st.size() && !in_path(st[k])) ++k;
  ASSERT_LT(k, st.size()) << "the trolley never came into the path";
  std::size_t still = k;
  while (still < st.size() && speed(st[still]) > kStill_mps) ++still;
  ASSERT_LT(still, st.size()) << "the robot never stopped for the trolley";
  std::size_t moving = still;
  while (moving < st.size() && speed(st[moving]) <= kMoving_mps) ++moving;
  ASSERT_LT(moving, st.size()) << "the robot never moved on";
  int held_way_blocked = 0;
  for (std::size_t j = still; j < moving; ++j) held_way_blocked += st[j].status == Status::way_blocked ? 1 : 0;
  const double held_cycles = static_cast<double>(std::max<std::size_t>(1, moving - still));
  const double hold_s = st[moving].t - st[still].t;
  std::cout << "stop_trolley_left_in_the_way: in path t = " << st[k].t << " s; standstill +" << st[still].t - st[k].t
            << " s; held " << hold_s << " s (" << 100.0 * held_way_blocked / held_cycles
            << " % way_blocked); reached the goal " << r.log.reached_goal << " at t = " << r.log.end_time
            << " s; min clearance " << r.metrics.min_clearance_m << " m; collisions " << r.log.collisions << "\n";
  EXPECT_LE(st[still].t - st[k].t, kStopGate_s + 1.0) << "the stop for what appears stays";
  EXPECT_GE(hold_s, kHoldAtLeastS) << "the stop must hold a while: it could be someone who walks on";
  EXPECT_LE(hold_s, kHoldAtMostS) << "a static obstacle must become a way round";
  EXPECT_GE(held_way_blocked, 0.9 * held_cycles) << "the hold says why";
  // In the lane the base stopped for (it may have turned in place to look along the way round).
  EXPECT_TRUE(in_lane(st[still].pose, st[moving].t)) << "the robot moved on while the trolley still stood in the path";
  EXPECT_TRUE(r.log.reached_goal) << "the corridor must lead round the trolley to the goal";
  EXPECT_EQ(r.log.collisions, 0);
  EXPECT_GT(r.metrics.min_clearance_m, 0.0);
}

// ... and where there is no way round the stop stays, saying so: something that fills the
// corridor from wall to wall comes out of the side opening and stays. From the standstill to the
// end of the walk (more than 40 s past kStaticObstacleS) the base stands, way_blocked, and
// touches nothing.
TEST(StopBehaviour, CorridorBlockedStaysStoppedAsWayBlocked) {
  const ProbedRun r = run_probed(suite_scenario("stop_corridor_blocked"), "blend", real_time_start);
  const double t_arrived = r.scenario.obstacles.front().waypoints.back().t;
  const auto& st = r.log.steps;
  std::size_t still = 0;
  while (still < st.size() && (st[still].t < t_arrived - 2.0 || planar_speed(st[still].command) > kStill_mps)) ++still;
  ASSERT_LT(still, st.size()) << "the robot never stopped";
  int blocked = 0, moving = 0;
  for (std::size_t j = still; j < st.size(); ++j) {
    blocked += st[j].status == Status::way_blocked ? 1 : 0;
    moving += planar_speed(st[j].command) > kStill_mps ? 1 : 0;
  }
  const double cycles = static_cast<double>(st.size() - still);
  std::cout << "stop_corridor_blocked: standstill t = " << st[still].t << " s; until the end (" << st.back().t
            << " s): way_blocked " << 100.0 * blocked / cycles << " %, moving " << 100.0 * moving / cycles
            << " %; min clearance " << r.metrics.min_clearance_m << " m; collisions " << r.log.collisions << "\n";
  EXPECT_GT(st.back().t - st[still].t, 40.0 + 10.0) << "the walk must last well past the static time";
  EXPECT_GE(blocked, 0.95 * cycles) << "no way round: the hold stays and says why";
  EXPECT_EQ(moving, 0) << "no creeping toward what blocks the corridor";
  EXPECT_EQ(st.back().status, Status::way_blocked);
  EXPECT_EQ(r.log.collisions, 0);
}
