// The error paths of `walkmate-bench run` into results.json: one input holds a scenario's file
// name, the scenario YAML, a map YAML and its PGM, split at "\n%%\n". A file that does not load
// goes through the runner (its error row carries the loaders' messages, raw bytes and all); a
// synthetic ran row carries the input's bytes in every string field and NaN figures. The rows
// are written as the first of two shards, merged, and both documents parsed back strictly: they
// must be valid UTF-8 JSON holding every row, errors intact (bytes escaped as \xNN).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_support.hpp"
#include "walkmate/bench/runner.hpp"
#include "walkmate/scenario/scenario.hpp"
#include "walkmate/sim/simulation.hpp"

namespace {
using nlohmann::json;
namespace fs = std::filesystem;

std::vector<std::string_view> split(std::string_view all, std::size_t parts) {
  constexpr std::string_view kSeparator = "\n%%\n";
  std::vector<std::string_view> out;
  while (out.size() + 1 < parts) {
    const std::size_t cut = all.find(kSeparator);
    if (cut == std::string_view::npos) break;
    out.push_back(all.substr(0, cut));
    all.remove_prefix(cut + kSeparator.size());
  }
  out.push_back(all);
  out.resize(parts);
  return out;
}

// Any bytes but '/' and NUL make a file name (on Linux names need not be UTF-8).
std::string file_name(std::string_view bytes) {
  std::string name = "s_";
  for (const char c : bytes.substr(0, 60)) {
    if (c != '/' && c != '\0') name += c;
  }
  return name + ".yaml";
}

json parse_or_trap(const std::string& text) {
  try {
    return json::parse(text);
  } catch (const json::exception&) {
    __builtin_trap();  // results.json must always be valid JSON
  }
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

walkmate::bench::ScenarioResult ran_row(const std::string& bytes) {
  walkmate::bench::ScenarioResult r;
  r.file = bytes;
  r.name = bytes.substr(0, 40);
  r.controller = "non_assisted";
  r.mode = bytes.substr(0, 8);
  walkmate::bench::RunMetrics m;
  m.min_clearance_m = std::numeric_limits<double>::quiet_NaN();
  m.time_s = std::numeric_limits<double>::infinity();
  m.collided_with = {bytes};
  m.statuses = {{bytes, 3}, {"ok", 1}};
  r.metrics = m;
  r.expect_failures = {bytes};
  return r;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::string_view> part = split(walkmate::fuzz::as_text(data, size), 4);
  // The YAMLs name files; device files would block or never end (not what a scenario folder holds).
  for (const std::string_view p : {part[1], part[2]}) {
    if (p.find("/dev") != std::string_view::npos || p.find("/proc") != std::string_view::npos) return -1;
  }
  namespace bench = walkmate::bench;
  walkmate::fuzz::write_temp("map.yaml", part[2]);
  walkmate::fuzz::write_temp("map.pgm", part[3]);
  const fs::path folder = fs::path(walkmate::fuzz::temp_dir().file("scenario"));
  fs::remove_all(folder);
  fs::create_directories(folder);
  const fs::path scenario = folder / file_name(part[0]);
  std::ofstream(scenario, std::ios::binary) << part[1];

  // Only files that do not load go through the runner: a loadable one would be simulated.
  bool loads = true;
  try {
    const walkmate::Scenario s = walkmate::load_scenario(scenario.string());
    const walkmate::sim::Simulation simulation(s);
  } catch (...) {
    loads = false;
  }
  std::vector<bench::ScenarioResult> rows;
  if (!loads) {
    bench::RunOptions options;
    options.controllers = {"non_assisted"};
    options.pictures = false;
    rows = bench::run_scenarios({scenario.string()}, options);
    if (rows.size() != 1 || !rows[0].error || rows[0].metrics) __builtin_trap();
  }
  rows.push_back(ran_row(std::string(part[1].substr(0, 200))));
  for (std::size_t i = 0; i < rows.size(); ++i) rows[i].run_index = 2 * i;  // all in shard 1 of 2

  const json doc = parse_or_trap(bench::results_json_text(rows));
  if (doc["scenarios"].size() != rows.size()) __builtin_trap();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const json& e = doc["scenarios"][i]["error"];
    if (rows[i].error ? e != bench::valid_utf8(*rows[i].error) : !e.is_null()) __builtin_trap();
  }

  // The same rows as two shards, merged: the merge reads what the writer wrote.
  bench::ShardInfo info;
  info.shard = {1, 2};
  info.pairs = 2 * rows.size();
  info.key = std::string(part[0].substr(0, 16));
  const fs::path d1 = folder / "shard1", d2 = folder / "shard2", out = folder / "merged";
  fs::create_directories(d1);
  fs::create_directories(d2);
  bench::write_results_json((d1 / "results.json").string(), rows, info);
  info.shard = {2, 2};
  bench::write_results_json((d2 / "results.json").string(), {}, info);
  try {
    (void)bench::merge_results({d1.string(), d2.string()}, out.string());
  } catch (const std::exception&) {
    __builtin_trap();  // two good shards always merge
  }
  const json merged = parse_or_trap(read(out / "results.json"));
  if (merged["scenarios"] != doc["scenarios"] || merged["summary"] != doc["summary"]) __builtin_trap();
  return 0;
}
