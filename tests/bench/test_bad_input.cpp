// Bad input never costs results (issue 24): each broken file next to a good scenario, through
// the walkmate-bench program: exit 2, the good scenario's results present, the broken one's row
// with its error, results.json valid UTF-8 JSON (parsed back strictly).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "bench/cli_support.hpp"
#include "walkmate/bench/runner.hpp"

using namespace walkmate::bench;
using walkmate::test::quoted;
using walkmate::test::read_json;
using walkmate::test::run_bench;
namespace fs = std::filesystem;

namespace {
const fs::path kBroken = fs::path(WALKMATE_SOURCE_DIR) / "tests/data/scenarios/broken";

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("walkmate_bad_input_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string good_scenario_text() {
  return std::string("version: 1\nname: good_walk\nmap: ") + WALKMATE_MAPS_DIR + "/aaf_care_home.yaml\n" +
         "start: {x: -30.0, y: -70.2, yaw: 0.0}\nmode: assisted\nroute:\n  - {x: -16.0, y: -70.2}\n" +
         "duration: 4\nseed: 3\nuser: {profile: steady, contact: back}\n";
}

// Runs the broken file and a good scenario together; checks what every such run must give.
void expect_good_results_survive(const fs::path& dir, const fs::path& broken, const std::string& error_mentions) {
  const fs::path good = dir / "good_walk.yaml";
  std::ofstream(good) << good_scenario_text();
  const fs::path out = dir / "out";
  const auto r = run_bench("run " + quoted(broken) + " " + quoted(good) + " --controller non_assisted --out " + quoted(out), dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  ASSERT_TRUE(fs::exists(out / "results.json")) << r.err;
  nlohmann::json j;
  ASSERT_NO_THROW(j = read_json(out / "results.json")) << "results.json is not valid UTF-8 JSON";
  ASSERT_EQ(j["scenarios"].size(), 2u);
  const nlohmann::json& bad = j["scenarios"][0];
  const nlohmann::json& ok = j["scenarios"][1];
  ASSERT_TRUE(bad["error"].is_string()) << bad.dump();
  EXPECT_NE(bad["error"].get<std::string>().find(error_mentions), std::string::npos) << bad["error"];
  EXPECT_FALSE(bad.contains("success"));
  EXPECT_TRUE(ok["error"].is_null()) << ok.dump();
  EXPECT_EQ(ok["name"], "good_walk");
  EXPECT_TRUE(ok["success"].is_boolean());
  EXPECT_GT(ok["path_length_m"].get<double>(), 0.1);
  EXPECT_EQ(j["summary"]["errors"], 1);
  EXPECT_EQ(j["summary"]["exit_status"], 2);
}

// A map whose PGM is random bytes (fixed seed), and a scenario on it.
fs::path scenario_on_random_pgm(const fs::path& dir) {
  std::mt19937 rng(19);
  std::string bytes(4000, '\0');
  for (char& c : bytes) c = static_cast<char>(rng() & 0xFF);
  std::ofstream(dir / "noise.pgm", std::ios::binary) << bytes;
  std::ofstream(dir / "noise.yaml") << "image: noise.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
                                       "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  const fs::path s = dir / "a_noise_map.yaml";
  std::ofstream(s) << "version: 1\nname: noise_map\nmap: noise.yaml\nstart: {x: 1, y: 1, yaw: 0}\nmode: assisted\n"
                      "route: [{x: 2, y: 1}]\n";
  return s;
}
}  // namespace

TEST(BenchBadInput, UnclosedYamlBesideAGoodScenario) {
  WALKMATE_REQUIRE_BENCH_CLI();
  expect_good_results_survive(temp_dir("unclosed"), kBroken / "unclosed_yaml.yaml", "unclosed_yaml.yaml");
}

TEST(BenchBadInput, NanBesideAGoodScenario) {
  WALKMATE_REQUIRE_BENCH_CLI();
  expect_good_results_survive(temp_dir("nan"), kBroken / "nan_value.yaml", "start.x");
}

TEST(BenchBadInput, MissingMapBesideAGoodScenario) {
  WALKMATE_REQUIRE_BENCH_CLI();
  expect_good_results_survive(temp_dir("missing_map"), kBroken / "missing_map.yaml", "no_such_building.yaml");
}

TEST(BenchBadInput, UnknownProfileBesideAGoodScenario) {
  WALKMATE_REQUIRE_BENCH_CLI();
  expect_good_results_survive(temp_dir("profile"), kBroken / "unknown_profile.yaml", "sprinter");
}

TEST(BenchBadInput, RandomBytesPgmBesideAGoodScenario) {
  // The crash of issue 24: the map reader's message carried the PGM's raw bytes and the JSON
  // writer refused them, losing every row.
  WALKMATE_REQUIRE_BENCH_CLI();
  const fs::path dir = temp_dir("random_pgm");
  expect_good_results_survive(dir, scenario_on_random_pgm(dir), "noise.pgm");
}

TEST(BenchBadInput, NonUtf8FileNameBesideAGoodScenario) {
  WALKMATE_REQUIRE_BENCH_CLI();
  const fs::path dir = temp_dir("non_utf8_name");
  const fs::path broken = dir / "a_caf\xE9_\xFF.yaml";  // Latin-1 bytes, not UTF-8
  std::ofstream(broken) << "version: 1\nname: caf\xE9\nmap: caf\xE9_missing.yaml\nstart: {x: 1, y: 1}\nmode: assisted\n"
                           "route: [{x: 2, y: 1}]\n";
  expect_good_results_survive(dir, broken, "caf\\xE9");
  const nlohmann::json j = read_json(dir / "out" / "results.json");
  EXPECT_NE(j["scenarios"][0]["file"].get<std::string>().find("a_caf\\xE9_\\xFF.yaml"), std::string::npos)
      << j["scenarios"][0]["file"];
}

TEST(BenchBadInput, TruncatedYamlBesideAGoodScenario) {
  WALKMATE_REQUIRE_BENCH_CLI();
  const fs::path dir = temp_dir("truncated");
  const std::string text = good_scenario_text();
  const fs::path broken = dir / "a_truncated.yaml";
  std::ofstream(broken) << text.substr(0, text.find("y: -70.2}") + 4);  // cut inside the route's flow map
  expect_good_results_survive(dir, broken, "a_truncated.yaml");
}

TEST(BenchResultsJson, InvalidUtf8BecomesEscapedBytes) {
  EXPECT_EQ(valid_utf8("plain"), "plain");
  EXPECT_EQ(valid_utf8("caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80"), "caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80");
  EXPECT_EQ(valid_utf8("caf\xE9"), "caf\\xE9");
  EXPECT_EQ(valid_utf8("\xC0\xAF"), "\\xC0\\xAF");          // overlong '/'
  EXPECT_EQ(valid_utf8("\xED\xA0\x80"), "\\xED\\xA0\\x80");  // a UTF-16 surrogate
  EXPECT_EQ(valid_utf8("\xF4\x90\x80\x80"), "\\xF4\\x90\\x80\\x80");  // above U+10FFFF
  EXPECT_EQ(valid_utf8("\xE2\x82"), "\\xE2\\x82");          // cut short
  EXPECT_EQ(valid_utf8(std::string("a\0b", 3)), std::string("a\0b", 3));
}

TEST(BenchResultsJson, RawBytesInEveryFieldStillGiveValidJson) {
  ScenarioResult r;
  r.file = "maps/\xFF\xFE.yaml";
  r.name = "n\xE9";
  r.error = "maps/x.pgm: bad header 'P\x89\x01\xC3'";
  ScenarioResult ran;
  ran.name = "ok";
  ran.metrics = walkmate::bench::RunMetrics{};
  ran.metrics->statuses.push_back({"st\xE9", 2});
  ran.metrics->collided_with = {"box\x80"};
  ran.expect_failures = {"time \xFF"};
  const std::string text = results_json_text({r, ran});
  nlohmann::json j;
  ASSERT_NO_THROW(j = nlohmann::json::parse(text));
  EXPECT_EQ(j["scenarios"][0]["error"], "maps/x.pgm: bad header 'P\\x89\x01\\xC3'");  // byte 1 is valid UTF-8
  EXPECT_EQ(j["scenarios"][0]["file"], "maps/\\xFF\\xFE.yaml");
  EXPECT_TRUE(j["scenarios"][1]["statuses"].contains("st\\xE9"));
  EXPECT_EQ(j["scenarios"][1]["collided_with"][0], "box\\x80");
  EXPECT_EQ(j["summary"]["errors"], 1);
}

TEST(BenchResultsJson, WrittenAtomicallyOverTheOldFile) {
  const fs::path dir = temp_dir("atomic");
  const fs::path path = dir / "results.json";
  ScenarioResult r;
  r.name = "first";
  r.error = "x";
  write_results_json(path.string(), {r});
  r.name = "second";
  write_results_json(path.string(), {r});
  EXPECT_EQ(read_json(path)["scenarios"][0]["name"], "second");
  EXPECT_FALSE(fs::exists(dir / "results.json.tmp"));
  // An unwritable target leaves no partial file and says which path failed.
  try {
    write_results_json((dir / "no_such_folder" / "results.json").string(), {r});
    FAIL() << "expected an error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_folder"), std::string::npos) << e.what();
  }
}
