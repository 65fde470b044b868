// A planner that answers late (the benchmark's blend_late_corridor row: a corridor every 5 s of
// step time, as a planner starved of CPU gives it; the long-session test ran the robot's threaded
// configuration at sixty times real time on a loaded CI machine, and its heavy leaner stood
// under a 50 N push for twenty minutes until the knee cut out). The base had been turned across
// the corridor by an old corridor's heading, near a doorway's jamb: the push on its side read as
// a turn the compliance gave little weight, and the corridor led at u_h's walking speed, none.
// It must lead at the pace the push asks for (IntentOutput::pushed_velocity) and walk on.
#include <gtest/gtest.h>

#include <iostream>
#include <thread>
#include <vector>

#include "reliability/run_helpers.hpp"

using namespace walkmate;
using namespace walkmate::reliability;

TEST(LateCorridor, AHeavyLeanerWalksOnWhenThePlannerAnswersLate) {
  Scenario base = load_scenario(std::string(WALKMATE_SOURCE_DIR) + "/benchmarks/scenarios/session_loop_30min.yaml");
  base.user.profile = UserProfile::heavy_leaner;
  // Seeds of the long-session test's heavy leaner and the three after it (all four stood before),
  // in parallel as the long sessions run.
  const std::vector<int> seeds = {35, 36, 37, 38};
  std::vector<ProbedRun> runs(seeds.size());
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    threads.emplace_back([&, i] {
      Scenario s = base;
      s.seed = seeds[i];
      runs[i] = run_probed(s, "blend_late_corridor");
    });
  }
  for (std::thread& t : threads) t.join();
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    const ProbedRun& r = runs[i];
    const int seed = seeds[i];
    int thermal_stops = 0, max_temp_status = 0;
    for (const sim::StepRecord& k : r.log.steps) thermal_stops += k.status == Status::thermal_stop;
    for (const ProbeRecord& p : r.probe->records()) max_temp_status = std::max(max_temp_status, p.max_temperature_status);
    std::cout << "seed " << seed << ": path " << r.metrics.path_length_m << " m, thermal stop steps " << thermal_stops
              << ", knee max " << r.metrics.max_knee_temperature_c << " C, agreement " << r.metrics.agreement << "\n";
    EXPECT_EQ(r.log.collisions, 0) << seed;
    EXPECT_EQ(thermal_stops, 0) << seed;
    EXPECT_LT(max_temp_status, 2) << seed;
    // Walking on: the walks that stood covered 65-151 m in 30 minutes, those that walk 365-405 m.
    EXPECT_GE(r.metrics.path_length_m, 300.0) << seed;
  }
}
