// results.json reports each run's simulation speed (simulated seconds per wall second), and a
// second controller on the same map shares the first one's map set-up without changing the run.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "walkmate/bench/runner.hpp"

using namespace walkmate;
using namespace walkmate::bench;

namespace {
const std::string kSuite = WALKMATE_MAPS_DIR "/scenarios";
}  // namespace

TEST(BenchSimSpeed, ResultsJsonGivesSimulatedSecondsPerWallSecond) {
  Scenario s = load_scenario(kSuite + "/gdc_doorway.yaml");
  s.duration = 5.0;
  const ScenarioResult r = run_one(s, default_controller(s));
  ASSERT_TRUE(r.metrics) << (r.error ? *r.error : "");
  const nlohmann::json row = nlohmann::json::parse(results_json_text({r}))["scenarios"][0];
  ASSERT_TRUE(row.contains("sim_speed"));
  ASSERT_TRUE(row["sim_speed"].is_number());
  EXPECT_GT(row["sim_speed"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(row["sim_speed"].get<double>(), row["time_s"].get<double>() / row["wall_s"].get<double>());
}

TEST(BenchSimSpeed, RunsOnOneMapAreTheSameWhetherTheMapIsSetUpOrShared) {
  // The map-derived fields and grids are built by the first controller and copied by the next
  // ones (DistanceField::build, GridSearch): the second run must equal the first exactly.
  Scenario s = load_scenario(kSuite + "/care_home_chair.yaml");
  s.duration = 30.0;
  const ScenarioResult a = run_one(s, "blend");
  const ScenarioResult b = run_one(s, "blend");
  ASSERT_TRUE(a.metrics && b.metrics);
  EXPECT_EQ(a.metrics->collisions, b.metrics->collisions);
  EXPECT_EQ(a.metrics->min_clearance_m, b.metrics->min_clearance_m);
  EXPECT_EQ(a.metrics->path_length_m, b.metrics->path_length_m);
  EXPECT_EQ(a.metrics->agreement, b.metrics->agreement);
  EXPECT_EQ(a.metrics->time_s, b.metrics->time_s);
}
