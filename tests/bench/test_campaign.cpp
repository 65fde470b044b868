// Campaigns (issue 19): `run --shard K/N` runs disjoint parts of the (scenario x seed) list and
// `merge` joins them into what a single run writes; the progress line of long runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "bench/cli_support.hpp"
#include "walkmate/bench/runner.hpp"
#include "walkmate/core/error.hpp"

using namespace walkmate;
using namespace walkmate::bench;
using walkmate::test::quoted;
using walkmate::test::read_json;
using walkmate::test::run_bench;
namespace fs = std::filesystem;

namespace {
fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("walkmate_campaign_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A short walk on the care home corridor (absolute map path), a box beside the route.
void write_walk(const fs::path& p, const std::string& name, double box_x, int seed) {
  std::ofstream f(p);
  f << "version: 1\nname: " << name << "\nmap: " << WALKMATE_MAPS_DIR << "/aaf_care_home.yaml\n"
    << "start: {x: -30.0, y: -70.2, yaw: 0.0}\nmode: assisted\nroute:\n  - {x: -16.0, y: -70.2}\n"
    << "duration: 5\nseed: " << seed << "\nuser: {profile: steady, contact: back}\n"
    << "obstacles:\n  - {type: box, x: " << box_x << ", y: -70.0, yaw: 0.3, size_x: 0.45, size_y: 0.45}\n";
}

// Rows without the fields that measure the machine rather than the run.
nlohmann::json without_timing(nlohmann::json rows) {
  for (nlohmann::json& r : rows) {
    for (const char* k : {"wall_s", "cycle_us", "sim_speed"}) r.erase(k);
  }
  return rows;
}
}  // namespace

TEST(BenchShard, ParseShardAcceptsKOverNOnly) {
  const Shard s = parse_shard("2/8");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 8);
  for (const char* bad : {"0/3", "4/3", "3", "a/b", "1/0", "-1/3", "1/3x", ""}) {
    EXPECT_THROW((void)parse_shard(bad), InputError) << bad;
  }
  try {
    (void)parse_shard("4/3");
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "--shard");
    EXPECT_EQ(e.value(), "4/3");
  }
}

TEST(BenchShard, EveryPairIsInExactlyOneShard) {
  for (int n = 1; n <= 7; ++n) {
    std::vector<int> owners(100, 0);
    for (int k = 1; k <= n; ++k) {
      std::size_t share = 0;
      for (std::size_t u = 0; u < owners.size(); ++u) {
        if (in_shard(u, Shard{k, n})) {
          ++owners[u];
          ++share;
        }
      }
      EXPECT_LE(share, owners.size() / static_cast<std::size_t>(n) + 1) << "even shares";
    }
    for (std::size_t u = 0; u < owners.size(); ++u) EXPECT_EQ(owners[u], 1) << "pair " << u << " of " << n << " shards";
  }
}

TEST(BenchShard, ThreeShardsMergeIntoTheSingleRun) {
  WALKMATE_REQUIRE_BENCH_CLI();
  const fs::path dir = temp_dir("merge");
  const fs::path suite = dir / "suite";
  fs::create_directories(suite);
  write_walk(suite / "a_walk.yaml", "a_walk", -23.0, 3);
  // A file that cannot be loaded, between good ones: its one error row keeps its place.
  std::ofstream(suite / "b_broken.yaml") << "version: 1\nname: b_broken\nmap: nowhere.yaml\nstart: {x: 0, y: 0}\nmode: fly\n";
  write_walk(suite / "c_walk.yaml", "c_walk", -21.0, 11);
  write_walk(suite / "d_walk.yaml", "d_walk", -25.0, 7);
  const std::string common = quoted(suite) + " " + quoted(dir / "no_such.yaml") +
                             " --seeds 2 --controller non_assisted --controller reactive";
  const auto single = run_bench("run " + common + " --jobs 2 --out " + quoted(dir / "single"), dir);
  ASSERT_EQ(single.exit_code, 2) << single.err;  // the broken file and the missing path
  std::string shard_dirs;
  for (int k = 1; k <= 3; ++k) {
    const fs::path out = dir / ("shard" + std::to_string(k));
    const std::string jobs = k == 2 ? "1" : "2";  // the parts do not depend on --jobs
    const auto r = run_bench("run " + common + " --jobs " + jobs + " --shard " + std::to_string(k) + "/3 --out " + quoted(out), dir);
    EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1 || r.exit_code == 2) << r.err;
    ASSERT_TRUE(fs::exists(out / "results.json")) << r.err;
    shard_dirs += " " + quoted(out);
  }
  // The shards in any order on the command line.
  const auto merged = run_bench("merge" + std::string(" ") + quoted(dir / "shard3") + " " + quoted(dir / "shard1") + " " +
                                    quoted(dir / "shard2") + " --out " + quoted(dir / "merged"),
                                dir);
  EXPECT_EQ(merged.exit_code, single.exit_code) << merged.err;

  const nlohmann::json a = read_json(dir / "single" / "results.json");
  const nlohmann::json b = read_json(dir / "merged" / "results.json");
  ASSERT_EQ(a["scenarios"].size(), 3u * 2u * 2u + 2u);  // 3 walks x 2 seeds x 2 controllers, 2 error rows
  ASSERT_EQ(b["scenarios"].size(), a["scenarios"].size());
  const nlohmann::json ra = without_timing(a["scenarios"]), rb = without_timing(b["scenarios"]);
  for (std::size_t i = 0; i < ra.size(); ++i) EXPECT_EQ(ra[i], rb[i]) << "row " << i;
  EXPECT_EQ(a["summary"], b["summary"]);
  EXPECT_EQ(a["version"], b["version"]);
  EXPECT_EQ(a["tool"], b["tool"]);
  EXPECT_FALSE(b.contains("shard"));
  // Each part ran a third of the pairs, none twice; every picture and session file came along.
  std::size_t rows_in_shards = 0;
  for (int k = 1; k <= 3; ++k) rows_in_shards += read_json(dir / ("shard" + std::to_string(k)) / "results.json")["scenarios"].size();
  EXPECT_EQ(rows_in_shards, a["scenarios"].size());
  std::size_t pictures = 0;
  for (const nlohmann::json& r : b["scenarios"]) {
    if (!r.contains("picture")) continue;
    ++pictures;
    const std::string stem = fs::path(r["picture"].get<std::string>()).stem().string();
    EXPECT_TRUE(fs::exists(dir / "merged" / r["picture"].get<std::string>())) << r["picture"];
    EXPECT_TRUE(fs::exists(dir / "merged" / (stem + ".session.json"))) << stem;
    EXPECT_TRUE(fs::exists(dir / "merged" / (stem + ".session.svg"))) << stem;
  }
  EXPECT_EQ(pictures, 12u);
  // The runs differ from each other (the comparison above is not between empty rows).
  std::set<double> lengths;
  for (const nlohmann::json& r : a["scenarios"]) {
    if (r.contains("path_length_m")) lengths.insert(r["path_length_m"].get<double>());
  }
  EXPECT_GE(lengths.size(), 6u);
}

TEST(BenchShard, MergeRefusesMissingOverlappingAndForeignShards) {
  WALKMATE_REQUIRE_BENCH_CLI();
  const fs::path dir = temp_dir("merge_errors");
  write_walk(dir / "walk.yaml", "walk", -23.0, 3);
  const std::string common = quoted(dir / "walk.yaml") + " --seeds 3 --controller non_assisted";
  for (int k = 1; k <= 3; ++k) {
    const auto r = run_bench("run " + common + " --shard " + std::to_string(k) + "/3 --out " + quoted(dir / ("s" + std::to_string(k))), dir);
    ASSERT_TRUE(fs::exists(dir / ("s" + std::to_string(k)) / "results.json")) << r.err;
  }
  const std::string s1 = quoted(dir / "s1"), s2 = quoted(dir / "s2"), s3 = quoted(dir / "s3");
  const std::string out = " --out " + quoted(dir / "merged");

  auto missing = run_bench("merge " + s1 + " " + s3 + out, dir);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("missing shard(s)"), std::string::npos) << missing.err;
  EXPECT_NE(missing.err.find("2/3"), std::string::npos) << missing.err;

  auto twice = run_bench("merge " + s1 + " " + s2 + " " + s3 + " " + s2 + out, dir);
  EXPECT_EQ(twice.exit_code, 2);
  EXPECT_NE(twice.err.find("given twice"), std::string::npos) << twice.err;

  // A shard of another run (other seeds) and one of another version.
  run_bench("run " + quoted(dir / "walk.yaml") + " --seeds 2 --controller non_assisted --shard 2/3 --out " + quoted(dir / "other"), dir);
  auto foreign = run_bench("merge " + s1 + " " + quoted(dir / "other") + " " + s3 + out, dir);
  EXPECT_EQ(foreign.exit_code, 2);
  EXPECT_NE(foreign.err.find("not a shard of the same run"), std::string::npos) << foreign.err;

  fs::create_directories(dir / "old");
  nlohmann::json old = read_json(dir / "s2" / "results.json");
  old["tool"] = "walkmate-bench 0.0.1";
  std::ofstream(dir / "old" / "results.json") << old.dump(2);
  auto version = run_bench("merge " + s1 + " " + quoted(dir / "old") + " " + s3 + out, dir);
  EXPECT_EQ(version.exit_code, 2);
  EXPECT_NE(version.err.find("different walkmate-bench versions"), std::string::npos) << version.err;
  EXPECT_NE(version.err.find("0.0.1"), std::string::npos) << version.err;

  // A plain run is not a shard.
  run_bench("run " + common + " --out " + quoted(dir / "plain"), dir);
  auto plain = run_bench("merge " + quoted(dir / "plain") + out, dir);
  EXPECT_EQ(plain.exit_code, 2);
  EXPECT_NE(plain.err.find("run --shard"), std::string::npos) << plain.err;
  EXPECT_FALSE(fs::exists(dir / "merged" / "results.json")) << "no merge written from bad inputs";

  auto bad_shard = run_bench("run " + common + " --shard 4/3 --out " + quoted(dir / "bad"), dir);
  EXPECT_EQ(bad_shard.exit_code, 2);
  EXPECT_NE(bad_shard.err.find("--shard"), std::string::npos) << bad_shard.err;
}

TEST(BenchProgress, LineShowsCountsRateEtaAndOutcomes) {
  Progress p;
  p.total = 2000;
  p.done = 120;
  p.successes = 110;
  p.with_collisions = 3;
  p.errors = 1;
  p.elapsed_s = 40.0;  // 3 runs/s: 1880 left take 626.7 s
  EXPECT_EQ(format_progress(p), "[ 120/2000]   6 %  3.0 runs/s  ETA 10m27s  110 ok  3 collided  1 error");
  p.done = 500;
  p.elapsed_s = 20.0;  // 25 runs/s: 1500 left take a minute
  EXPECT_EQ(format_progress(p), "[ 500/2000]  25 %  25 runs/s  ETA 1m00s  110 ok  3 collided  1 error");
  p.errors = 0;
  p.done = 0;
  p.successes = p.with_collisions = 0;
  p.elapsed_s = 0.0;
  EXPECT_EQ(format_progress(p), "[   0/2000]   0 %  0.00 runs/s  ETA --  0 ok  0 collided");
  p.done = p.total = 8;
  p.successes = 7;
  p.errors = 2;
  p.elapsed_s = 4000.0;
  EXPECT_EQ(format_progress(p), "[8/8] 100 %  0.00 runs/s  done in 1h06m40s  7 ok  0 collided  2 errors");
}

TEST(BenchProgress, LogGetsALineEveryIntervalTerminalOneUpdatingLine) {
  auto printed = [](bool terminal) {
    std::FILE* f = std::tmpfile();
    ProgressPrinter printer(f, terminal, 5.0);
    Progress p;
    p.total = 100;
    for (int k = 0; k <= 100; ++k) {  // a run every 0.2 s for 20 s
      p.done = static_cast<std::size_t>(k);
      p.elapsed_s = static_cast<double>(k) / 5.0;
      printer.update(p);
    }
    std::rewind(f);
    std::string text;
    for (int c = std::fgetc(f); c != EOF; c = std::fgetc(f)) text += static_cast<char>(c);
    std::fclose(f);
    return text;
  };
  const std::string log = printed(false);
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 4) << log;  // at 5, 10, 15 s and the end
  EXPECT_EQ(log.find('\r'), std::string::npos);
  EXPECT_NE(log.find("[ 25/100]"), std::string::npos) << log;
  EXPECT_NE(log.find("[100/100] 100 %"), std::string::npos) << log;
  std::FILE* nothing = std::tmpfile();
  ProgressPrinter(nothing, true).update(Progress{});
  EXPECT_EQ(std::ftell(nothing), 0L) << "no line for a run with nothing to do";
  std::fclose(nothing);
  const std::string tty = printed(true);
  EXPECT_EQ(std::count(tty.begin(), tty.end(), '\n'), 1) << "one line, rewritten";
  EXPECT_GE(std::count(tty.begin(), tty.end(), '\r'), 50);
  EXPECT_NE(tty.find("\033[K"), std::string::npos);
}
