// The benchmark writes <scenario>.session.json and .session.svg next to results.json for every
// run, and the session's figures agree with the benchmark's own truth-based metrics on a real
// map (the robot's odometry and clock against the simulator's true path and time).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "walkmate/bench/runner.hpp"

namespace fs = std::filesystem;

TEST(SessionBench, EveryRunWritesASessionSummaryThatAgreesWithTheMetrics) {
  const fs::path out = fs::temp_directory_path() / ("walkmate_session_bench_" + std::to_string(::getpid()));
  fs::remove_all(out);
  walkmate::bench::RunOptions options;
  options.out_dir = out.string();
  const std::string file = std::string(WALKMATE_MAPS_DIR) + "/scenarios/care_home_corridor_straight.yaml";
  const auto rows = walkmate::bench::run_scenarios({file}, options);
  ASSERT_EQ(rows.size(), 1u);
  ASSERT_FALSE(rows[0].error) << *rows[0].error;
  const walkmate::bench::RunMetrics& m = *rows[0].metrics;
  const fs::path json_path = out / (rows[0].name + ".session.json");
  const fs::path svg_path = out / (rows[0].name + ".session.svg");
  ASSERT_TRUE(fs::exists(json_path));
  ASSERT_TRUE(fs::exists(svg_path));
  std::ifstream in(json_path);
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json j = nlohmann::json::parse(text.str());
  // Odometry is noisy and slips: within 5 % of the true path; the clock within one cycle.
  EXPECT_NEAR(j.at("distance_m").get<double>(), m.path_length_m, 0.05 * m.path_length_m);
  EXPECT_NEAR(j.at("session_time_s").get<double>(), m.time_s, 0.021);
  EXPECT_LE(j.at("max_speed_mps").get<double>(), 0.35 + 0.05);  // the trial's limit, plus noise
  EXPECT_GT(j.at("pushes").at("count").get<int>(), 0);
  EXPECT_GT(j.at("pushes").at("mean_force_n").get<double>(), 0.0);
  EXPECT_NEAR(j.at("thermal").at("max_knee_temperature_c").get<double>(), m.max_knee_temperature_c, 1e-9);
  EXPECT_GT(j.at("min_clearance").at("clearance_m").get<double>(), 0.0);
  EXPECT_GT(j.at("path").at("points").size(), 50u);
  fs::remove_all(out);
}
