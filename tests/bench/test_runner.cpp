// The benchmark runner end to end over real maps: results.json has every field of the spec,
// exit codes follow the spec with a broken scenario in the run, runs are deterministic, and the
// benchmark discriminates (the non-assisted loop hits the chair it is pushed into).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "walkmate/bench/metrics.hpp"
#include "walkmate/bench/runner.hpp"

using namespace walkmate;
using namespace walkmate::bench;
namespace fs = std::filesystem;

namespace {
const std::string kSuite = WALKMATE_MAPS_DIR "/scenarios";

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("walkmate_bench_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A short copy of a suite scenario (same map, via an absolute path).
std::string short_copy(const fs::path& dir, const std::string& name, double duration, const std::string& extra = "") {
  const fs::path p = dir / (name + ".yaml");
  std::ofstream f(p);
  f << "version: 1\nname: " << name << "\nmap: " << WALKMATE_MAPS_DIR << "/aaf_care_home.yaml\n"
    << "start: {x: -30.0, y: -70.2, yaw: 0.0}\nmode: assisted\nroute:\n  - {x: -16.0, y: -70.2}\n"
    << "duration: " << duration << "\nseed: 3\nuser: {profile: steady, contact: back}\n"
    << "obstacles:\n  - {type: box, x: -23.0, y: -70.0, yaw: 0.3, size_x: 0.45, size_y: 0.45}\n"
    << extra;
  return p.string();
}
}  // namespace

TEST(BenchRunner, NonAssistedIsPushedIntoTheChair) {
  const Scenario s = load_scenario(kSuite + "/care_home_chair_non_assisted.yaml");
  const ScenarioResult r = run_one(s, "non_assisted");
  ASSERT_FALSE(r.error) << *r.error;
  ASSERT_TRUE(r.metrics);
  EXPECT_GE(r.metrics->collisions, 1);
  EXPECT_FALSE(r.metrics->success);
  EXPECT_DOUBLE_EQ(r.metrics->min_clearance_m, 0.0);
  ASSERT_FALSE(r.metrics->collided_with.empty());
  EXPECT_EQ(r.metrics->collided_with.front(), "box");
  EXPECT_TRUE(r.expect_failures.empty());  // the scenario expects it to fail
}

TEST(BenchRunner, NonAssistedWalksTheStraightCorridor) {
  const Scenario s = load_scenario(kSuite + "/care_home_corridor_straight.yaml");
  const ScenarioResult r = run_one(s, "non_assisted");
  ASSERT_TRUE(r.metrics) << (r.error ? *r.error : "");
  EXPECT_TRUE(r.metrics->success);
  EXPECT_EQ(r.metrics->collisions, 0);
  EXPECT_GT(r.metrics->agreement, 0.9);
  EXPECT_LE(r.metrics->max_speed_mps, s.limits.max_speed + 1e-9);
  EXPECT_LE(r.metrics->max_accel_mps2, s.limits.max_accel + 1e-6);
  EXPECT_NEAR(r.metrics->path_length_m, 12.0, 0.8);
}

TEST(BenchRunner, SameSeedSameResults) {
  const Scenario s = load_scenario(kSuite + "/care_home_tremor.yaml");
  const ScenarioResult a = run_one(s, "non_assisted"), b = run_one(s, "non_assisted");
  ASSERT_TRUE(a.metrics && b.metrics);
  EXPECT_EQ(a.metrics->time_s, b.metrics->time_s);
  EXPECT_EQ(a.metrics->path_length_m, b.metrics->path_length_m);
  EXPECT_EQ(a.metrics->min_clearance_m, b.metrics->min_clearance_m);
  EXPECT_EQ(a.metrics->agreement, b.metrics->agreement);
  EXPECT_EQ(a.metrics->tremor_hz, b.metrics->tremor_hz);
}

TEST(BenchRunner, ResultsJsonAndExitCodesWithABrokenScenario) {
  const fs::path dir = temp_dir("broken");
  const std::string good = short_copy(dir, "chair_short", 15.0, "expect: {collisions: 0}\n");
  const fs::path broken = dir / "broken.yaml";
  std::ofstream(broken) << "version: 1\nname: broken\nmap: nowhere.yaml\nstart: {x: 0, y: 0, yaw: 0}\nmode: fly\n";
  RunOptions o;
  o.controllers = {"non_assisted", "reactive"};
  o.jobs = 2;
  o.out_dir = (dir / "out").string();
  const std::vector<ScenarioResult> rows = run_scenarios({broken.string(), good}, o);
  ASSERT_EQ(rows.size(), 3u);  // the broken file's error row, then the good file twice
  EXPECT_TRUE(rows[0].error);
  EXPECT_NE(rows[0].error->find("mode"), std::string::npos) << *rows[0].error;
  EXPECT_FALSE(rows[1].error);
  EXPECT_EQ(exit_status(rows), 2);
  EXPECT_EQ(exit_status({rows[1], rows[2]}), rows[1].expect_failures.empty() && rows[2].expect_failures.empty() ? 0 : 1);
  write_results_json((dir / "out" / "results.json").string(), rows);
  std::ifstream f(dir / "out" / "results.json");
  const nlohmann::json j = nlohmann::json::parse(f);
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["tool"].get<std::string>().rfind("walkmate-bench ", 0), 0u);
  ASSERT_EQ(j["scenarios"].size(), 3u);
  EXPECT_FALSE(j["scenarios"][0]["error"].is_null());
  EXPECT_FALSE(j["scenarios"][0].contains("success"));  // no metrics for a scenario that could not run
  const auto& r = j["scenarios"][1];
  for (const char* k : {"name", "file", "mode", "profile", "error", "success", "reached_goal", "collisions", "min_clearance_m",
                        "time_s", "path_length_m", "max_speed_mps", "max_accel_mps2", "agreement", "cycle_us"}) {
    EXPECT_TRUE(r.contains(k)) << k;
  }
  EXPECT_TRUE(r["error"].is_null());
  EXPECT_EQ(r["mode"], "assisted");
  EXPECT_EQ(r["profile"], "steady");
  for (const char* k : {"p50", "p99", "max"}) EXPECT_TRUE(r["cycle_us"][k].is_number()) << k;
  EXPECT_FALSE(r.contains("follow"));
  const auto& sum = j["summary"];
  EXPECT_EQ(sum["scenarios"], 3);
  EXPECT_EQ(sum["errors"], 1);
  EXPECT_TRUE(sum["success_rate"].is_number());
  EXPECT_TRUE(sum["collisions"].is_number_integer());
  // One picture per run.
  EXPECT_TRUE(fs::exists(dir / "out" / rows[1].picture));
  EXPECT_TRUE(fs::exists(dir / "out" / rows[2].picture));
  EXPECT_NE(rows[1].picture, rows[2].picture);
}

TEST(BenchRunner, MissedExpectGivesExitOne) {
  const fs::path dir = temp_dir("missed");
  // The non-assisted loop is pushed into the chair: expecting no collision must miss.
  const std::string f = short_copy(dir, "chair_expect", 40.0, "expect: {collisions: 0}\n");
  RunOptions o;
  o.controllers = {"non_assisted"};
  const auto rows = run_scenarios({f}, o);
  ASSERT_EQ(rows.size(), 1u);
  ASSERT_FALSE(rows[0].error);
  EXPECT_FALSE(rows[0].expect_failures.empty());
  EXPECT_EQ(exit_status(rows), 1);
}

TEST(BenchRunner, FollowModeReportsFollowFigures) {
  const Scenario s = load_scenario(kSuite + "/care_home_follow_zara.yaml");
  const ScenarioResult r = run_one(s, default_controller(s));
  ASSERT_TRUE(r.metrics) << (r.error ? *r.error : "");
  ASSERT_TRUE(r.metrics->follow);
  EXPECT_GT(r.metrics->follow->mean_distance_m, 0.3);
  EXPECT_GE(r.metrics->follow->in_band_fraction, 0.0);
  EXPECT_LE(r.metrics->follow->in_band_fraction, 1.0);
  // The controller's own estimate of the person, scored against the simulator's person.
  const TrackingMetrics& t = r.metrics->follow->tracking;
  EXPECT_GT(t.tracking_fraction, 0.95);
  EXPECT_GT(t.mean_error_m, 0.0);
  EXPECT_LT(t.mean_error_m, 0.2);
  EXPECT_LE(t.p95_error_m, 0.4);
  EXPECT_EQ(t.wrong_person_fraction, 0.0);
  const std::string text = results_json_text({r});
  EXPECT_NE(text.find("\"in_band_fraction\""), std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(text);
  const nlohmann::json& tj = j["scenarios"][0]["follow"]["tracking"];
  for (const char* key : {"tracking_fraction", "mean_error_m", "p95_error_m", "id_switches", "id_switches_per_min",
                          "wrong_person_fraction", "losses"}) {
    EXPECT_TRUE(tj.contains(key)) << key;
  }
}

TEST(BenchMetrics, TrackingFiguresCountErrorsSwitchesAndLosses) {
  // 60 s at 10 Hz, designated from t = 1 s: on the person (0.1 m off) until 20 s, lost for 1 s,
  // back on a new track 2 m off (someone else) until 30 s, then on the person again.
  sim::RunLog log;
  for (int k = 0; k < 600; ++k) {
    sim::StepRecord r;
    r.t = 0.1 * k;
    r.person = {0.5 * r.t, 1.0};
    FollowedPersonOutput& e = r.person_estimate;
    if (r.t >= 1.0 - 1e-9) {
      e.track_id = r.t < 21.0 ? 4 : r.t < 30.0 ? 9 : 12;
      e.tracking = !(r.t >= 20.0 && r.t < 21.0);
      e.position = r.person + Vec2{0.0, (r.t >= 21.0 && r.t < 30.0) ? 2.0 : 0.1};
    }
    log.steps.push_back(r);
  }
  const TrackingMetrics t = compute_tracking(log);
  EXPECT_NEAR(t.tracking_fraction, 580.0 / 590.0, 1e-9);
  EXPECT_NEAR(t.wrong_person_fraction, 90.0 / 580.0, 1e-9);
  EXPECT_NEAR(t.mean_error_m, (490 * 0.1 + 90 * 2.0) / 580.0, 1e-9);
  EXPECT_NEAR(t.p95_error_m, 2.0, 1e-9);
  EXPECT_EQ(t.id_switches, 2);
  EXPECT_NEAR(t.id_switches_per_min, 2.0 / (58.9 / 60.0), 1e-9);
  EXPECT_EQ(t.losses, 1);
  // Nobody designated: all zero.
  for (sim::StepRecord& r : log.steps) r.person_estimate = {};
  const TrackingMetrics none = compute_tracking(log);
  EXPECT_EQ(none.tracking_fraction, 0.0);
  EXPECT_EQ(none.id_switches, 0);
}

TEST(BenchRunner, UnknownControllerIsAnErrorRow) {
  const Scenario s = load_scenario(kSuite + "/care_home_corridor_straight.yaml");
  const ScenarioResult r = run_one(s, "no_such_controller");
  ASSERT_TRUE(r.error);
  EXPECT_NE(r.error->find("no_such_controller"), std::string::npos);
}

TEST(BenchRunner, SeedsRunEachScenarioWithConsecutiveSeeds) {
  // --seeds 3: every file three times, with the file's seed, +1, +2, each with its own picture;
  // a run with one of those seeds alone gives the same figures.
  const fs::path dir = temp_dir("seeds");
  const std::string file = short_copy(dir, "seeded", 6.0);
  RunOptions options;
  options.controllers = {"non_assisted"};
  options.out_dir = (dir / "out").string();
  options.seeds = 3;
  const std::vector<ScenarioResult> rows = run_scenarios({file}, options);
  ASSERT_EQ(rows.size(), 3u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    ASSERT_TRUE(rows[i].metrics) << (rows[i].error ? *rows[i].error : "");
    EXPECT_EQ(rows[i].seed, 3u + i);
    EXPECT_EQ(rows[i].picture, "seeded__seed" + std::to_string(3 + i) + ".svg");
    EXPECT_TRUE(fs::exists(dir / "out" / rows[i].picture));
  }
  EXPECT_NE(rows[0].metrics->path_length_m, rows[1].metrics->path_length_m) << "different draws";
  Scenario s = load_scenario(file);
  s.seed = 4;
  const ScenarioResult alone = run_one(s, "non_assisted");
  ASSERT_TRUE(alone.metrics);
  EXPECT_EQ(alone.metrics->path_length_m, rows[1].metrics->path_length_m);
  EXPECT_EQ(alone.metrics->steps, rows[1].metrics->steps);
}
