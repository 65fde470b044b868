// walkmate-bench merge: the results.json of a campaign's shards joined into the one a single
// run with the same list and seeds writes (rows in run order, the summary recounted).
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "bench/results_json_internal.hpp"
#include "core/atomic_file.hpp"
#include "walkmate/bench/runner.hpp"
#include "walkmate/core/error.hpp"

namespace walkmate::bench {

namespace {
namespace fs = std::filesystem;
using nlohmann::json;

struct ShardFile {
  std::string dir, path;
  json doc;
  int index = 0, count = 0;
};

ShardFile read_shard(const std::string& dir) {
  ShardFile s;
  s.dir = dir;
  s.path = (fs::path(dir) / "results.json").string();
  std::ifstream in(s.path, std::ios::binary);
  if (!in) throw InputError(s.path, "", "", "cannot open (is " + dir + " the --out folder of a `run --shard`?)");
  std::stringstream text;
  text << in.rdbuf();
  try {
    s.doc = json::parse(text.str());
  } catch (const json::exception& e) {
    throw InputError(s.path, "", "", std::string("not valid JSON: ") + e.what());
  }
  if (!s.doc.is_object() || !s.doc.contains("scenarios") || !s.doc["scenarios"].is_array())
    throw InputError(s.path, "scenarios", "", "missing: not a walkmate-bench results.json");
  if (!s.doc.contains("shard") || !s.doc["shard"].is_object())
    throw InputError(s.path, "shard", "", "missing: this results.json was not written by `run --shard K/N`");
  const json& sh = s.doc["shard"];
  try {
    s.index = sh.at("index").get<int>();
    s.count = sh.at("count").get<int>();
    (void)sh.at("pairs").get<std::size_t>();
    (void)sh.at("key").get<std::string>();
  } catch (const json::exception& e) {
    throw InputError(s.path, "shard", sh.dump(), std::string("expected {index, count, pairs, key}: ") + e.what());
  }
  for (const json& row : s.doc["scenarios"]) {
    if (!row.is_object() || !row.contains("run_index") || !row["run_index"].is_number_unsigned())
      throw InputError(s.path, "scenarios[].run_index", row.is_object() ? row.value("name", "") : "", "missing or not a count");
  }
  return s;
}

std::string field_text(const json& doc, const char* key) { return doc.contains(key) ? doc[key].dump() : "(none)"; }

// Every shard must come from the same tool, format, list, seeds and controllers as the first.
void check_same_campaign(const ShardFile& first, const ShardFile& s) {
  for (const char* key : {"version", "tool"}) {
    if (field_text(first.doc, key) != field_text(s.doc, key))
      throw InputError(s.path, key, field_text(s.doc, key),
                       "differs from " + first.path + " (" + field_text(first.doc, key) + "): shards of different walkmate-bench versions");
  }
  for (const char* key : {"count", "pairs", "key"}) {
    if (first.doc["shard"][key] != s.doc["shard"][key])
      throw InputError(s.path, std::string("shard.") + key, s.doc["shard"][key].dump(),
                       "differs from " + first.path + " (" + first.doc["shard"][key].dump() +
                           "): not a shard of the same run (same scenario list, --seeds, --controller and N)");
  }
}
}  // namespace

int merge_results(const std::vector<std::string>& shard_dirs, const std::string& out_dir) {
  if (shard_dirs.empty()) throw InputError("", "DIR", "", "no shard folders given");
  std::vector<ShardFile> shards;
  for (const std::string& d : shard_dirs) shards.push_back(read_shard(d));
  const ShardFile& first = shards.front();
  std::map<int, const ShardFile*> by_index;
  for (const ShardFile& s : shards) {
    check_same_campaign(first, s);
    if (s.index < 1 || s.index > s.count)
      throw InputError(s.path, "shard.index", std::to_string(s.index), "outside 1.." + std::to_string(s.count));
    const auto [it, fresh] = by_index.emplace(s.index, &s);
    if (!fresh)
      throw InputError(s.path, "shard.index", std::to_string(s.index),
                       "shard " + std::to_string(s.index) + "/" + std::to_string(s.count) + " given twice (also " +
                           it->second->path + "): overlapping shards");
  }
  std::string absent;
  for (int k = 1; k <= first.count; ++k) {
    if (!by_index.count(k)) absent += (absent.empty() ? "" : ", ") + std::to_string(k) + "/" + std::to_string(first.count);
  }
  if (!absent.empty())
    throw InputError(first.path, "shard", absent,
                     "missing shard(s) among the folders given: the merge needs all " + std::to_string(first.count) +
                         " parts of this run");

  // Rows in run order; within one pair the shard's own order (the controllers') is kept.
  std::vector<std::pair<std::size_t, json>> rows;
  const std::size_t pairs = first.doc["shard"]["pairs"].get<std::size_t>();
  for (const auto& [index, s] : by_index) {
    for (const json& row : s->doc["scenarios"]) {
      const std::size_t u = row["run_index"].get<std::size_t>();
      if (u >= pairs)
        throw InputError(s->path, "scenarios[].run_index", std::to_string(u),
                         "beyond the run's " + std::to_string(pairs) + " (scenario x seed) pairs");
      if (!in_shard(u, Shard{index, first.count}))
        throw InputError(s->path, "scenarios[].run_index", std::to_string(u),
                         "does not belong to shard " + std::to_string(index) + "/" + std::to_string(first.count));
      rows.emplace_back(u, row);
    }
  }
  std::stable_sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  json list = json::array();
  for (auto& r : rows) list.push_back(std::move(r.second));

  fs::create_directories(out_dir);
  // Pictures, session summaries and whatever else a run writes per scenario, beside the rows.
  for (const auto& [index, s] : by_index) {
    std::error_code ec;
    if (fs::equivalent(s->dir, out_dir, ec)) continue;
    for (const fs::directory_entry& e : fs::directory_iterator(s->dir)) {
      const std::string name = e.path().filename().string();
      if (name == "results.json" || name == "index.html") continue;
      fs::copy(e.path(), fs::path(out_dir) / e.path().filename(),
               fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    }
  }
  json doc;
  doc["version"] = first.doc["version"];
  doc["tool"] = first.doc["tool"];
  doc["summary"] = results_summary(list);
  doc["scenarios"] = std::move(list);
  core::write_file_atomically((fs::path(out_dir) / "results.json").string(), results_document_text(doc));
  return doc["summary"]["exit_status"].get<int>();
}

}  // namespace walkmate::bench
