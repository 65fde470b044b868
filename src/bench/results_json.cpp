// results.json (spec/scenarios.md "Results"): every field the spec lists, with its meaning, plus
// extensions (controller, expect outcome, seed, picture, what each collision touched, intent
// direction error, compliance, knee temperature).
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include "walkmate/bench/runner.hpp"

namespace walkmate::bench {

namespace {
using nlohmann::json;

// JSON has no NaN/inf: such a figure is written as null.
json num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json row_json(const ScenarioResult& r) {
  json j;
  j["name"] = r.name;
  j["file"] = r.file;
  j["mode"] = r.mode.empty() ? json(nullptr) : json(r.mode);
  j["profile"] = r.profile.empty() ? json(nullptr) : json(r.profile);
  j["error"] = r.error ? json(*r.error) : json(nullptr);
  j["controller"] = r.controller.empty() ? json(nullptr) : json(r.controller);
  if (r.metrics) {
    const RunMetrics& m = *r.metrics;
    j["success"] = m.success;
    j["reached_goal"] = m.reached_goal;
    j["collisions"] = m.collisions;
    j["min_clearance_m"] = num(m.min_clearance_m);
    j["time_s"] = num(m.time_s);
    j["path_length_m"] = num(m.path_length_m);
    j["max_speed_mps"] = num(m.max_speed_mps);
    j["max_accel_mps2"] = num(m.max_accel_mps2);
    j["agreement"] = num(m.agreement);
    j["cycle_us"] = {{"p50", num(m.cycle_us.p50)}, {"p99", num(m.cycle_us.p99)}, {"max", num(m.cycle_us.max)}};
    if (m.follow) {
      j["follow"] = {{"min_distance_m", num(m.follow->min_distance_m)},
                     {"mean_distance_m", num(m.follow->mean_distance_m)},
                     {"in_band_fraction", num(m.follow->in_band_fraction)},
                     {"band_m", {num(m.follow->band_min_m), num(m.follow->band_max_m)}}};
      const TrackingMetrics& t = m.follow->tracking;
      j["follow"]["tracking"] = {{"tracking_fraction", num(t.tracking_fraction)},
                                 {"mean_error_m", num(t.mean_error_m)},
                                 {"p95_error_m", num(t.p95_error_m)},
                                 {"id_switches", t.id_switches},
                                 {"id_switches_per_min", num(t.id_switches_per_min)},
                                 {"wrong_person_fraction", num(t.wrong_person_fraction)},
                                 {"losses", t.losses}};
    }
    j["expect_met"] = r.expect_failures.empty();
    j["expect_failures"] = r.expect_failures;
    j["collided_with"] = m.collided_with;
    j["intent_direction_error_deg"] = num(m.intent_direction_error_deg);
    j["mean_compliance"] = num(m.mean_compliance);
    j["min_compliance"] = num(m.min_compliance);
    j["max_knee_temperature_c"] = num(m.max_knee_temperature_c);
    if (m.tremor_hz > 0.0) j["tremor_hz"] = num(m.tremor_hz);
    json st = json::object();
    for (const auto& [name, n] : m.statuses) st[name] = n;
    j["statuses"] = st;
    j["seed"] = r.seed;
    j["steps"] = m.steps;
    j["wall_s"] = num(r.wall_s);
    // Simulated seconds per wall second of this run (controller set-up, simulation, its pictures).
    j["sim_speed"] = num(r.wall_s > 0.0 ? m.time_s / r.wall_s : std::nan(""));
    if (!r.picture.empty()) j["picture"] = r.picture;
  }
  return j;
}
}  // namespace

std::string results_json_text(const std::vector<ScenarioResult>& rows) {
  json doc;
  doc["version"] = 1;
  doc["tool"] = "walkmate-bench " WALKMATE_BENCH_VERSION;
  json list = json::array();
  int errors = 0, ran = 0, succeeded = 0, collisions = 0, missed = 0;
  std::set<std::string> files;
  for (const ScenarioResult& r : rows) {
    list.push_back(row_json(r));
    files.insert(r.file);
    if (r.error) {
      ++errors;
      continue;
    }
    ++ran;
    if (r.metrics && r.metrics->success) ++succeeded;
    if (r.metrics) collisions += r.metrics->collisions;
    if (!r.expect_failures.empty()) ++missed;
  }
  doc["scenarios"] = list;
  doc["summary"] = {{"scenarios", rows.size()},
                    {"errors", errors},
                    {"success_rate", ran > 0 ? static_cast<double>(succeeded) / ran : 0.0},
                    {"collisions", collisions},
                    {"files", files.size()},
                    {"expect_failures", missed},
                    {"exit_status", exit_status(rows)}};
  return doc.dump(2) + "\n";
}

void write_results_json(const std::string& path, const std::vector<ScenarioResult>& rows) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot open for writing");
  f << results_json_text(rows);
  if (!f) throw std::runtime_error(path + ": write failed");
}

}  // namespace walkmate::bench
