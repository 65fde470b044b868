// results.json (docs/scenarios.md "Results"): every field the spec lists, with its meaning, plus
// extensions (controller, expect outcome, seed, picture, what each collision touched, intent
// direction error, compliance, knee temperature).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "bench/results_json_internal.hpp"
#include "core/atomic_file.hpp"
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
  j["kind"] = r.kind.empty() ? json(nullptr) : json(r.kind);
  j["map"] = r.map.empty() ? json(nullptr) : json(r.map);
  j["contact"] = r.contact.empty() ? json(nullptr) : json(r.contact);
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
                     {"min_passer_by_distance_m", num(m.follow->min_passer_by_distance_m)},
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
    j["push_direction_error_deg"] = num(m.push_direction_error_deg);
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
  j["run_index"] = r.run_index;
  return j;
}

// A string as valid UTF-8; object keys too (nlohmann::json refuses to write anything else).
void make_valid_utf8(json& j) {
  if (j.is_string()) {
    j = valid_utf8(j.get_ref<const std::string&>());
  } else if (j.is_array()) {
    for (json& e : j) make_valid_utf8(e);
  } else if (j.is_object()) {
    json fixed = json::object();
    for (auto& [key, value] : j.items()) {
      make_valid_utf8(value);
      fixed[valid_utf8(key)] = std::move(value);
    }
    j = std::move(fixed);
  }
}

// The length of the valid UTF-8 sequence at text[i], 0 when there is none (RFC 3629: no
// overlong forms, no surrogates, nothing above U+10FFFF).
std::size_t utf8_sequence_length(const std::string& text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b0 = byte(i);
  if (b0 < 0x80) return 1;
  std::size_t n = 0;
  unsigned char lo = 0x80, hi = 0xBF;  // the allowed range of the second byte
  if (b0 >= 0xC2 && b0 <= 0xDF) {
    n = 2;
  } else if (b0 >= 0xE0 && b0 <= 0xEF) {
    n = 3;
    if (b0 == 0xE0) lo = 0xA0;
    if (b0 == 0xED) hi = 0x9F;
  } else if (b0 >= 0xF0 && b0 <= 0xF4) {
    n = 4;
    if (b0 == 0xF0) lo = 0x90;
    if (b0 == 0xF4) hi = 0x8F;
  } else {
    return 0;
  }
  if (i + n > text.size()) return 0;
  if (byte(i + 1) < lo || byte(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k) {
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  }
  return n;
}
}  // namespace

std::string valid_utf8(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = utf8_sequence_length(text, i);
    if (n == 0) {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02X", static_cast<unsigned char>(text[i]));
      out += hex;
      ++i;
    } else {
      out.append(text, i, n);
      i += n;
    }
  }
  return out;
}

json results_summary(const json& rows) {
  std::size_t errors = 0, ran = 0, succeeded = 0, missed = 0;
  long long collisions = 0;
  std::set<std::string> files;
  for (const json& r : rows) {
    files.insert(r.value("file", ""));
    if (!r.value("error", json(nullptr)).is_null()) {
      ++errors;
      continue;
    }
    ++ran;
    if (r.value("success", false)) ++succeeded;
    collisions += r.value("collisions", 0LL);
    if (!r.value("expect_failures", json::array()).empty()) ++missed;
  }
  const int exit_status = errors > 0 ? 2 : missed > 0 ? 1 : 0;
  return {{"scenarios", rows.size()},
          {"errors", errors},
          {"success_rate", ran > 0 ? static_cast<double>(succeeded) / static_cast<double>(ran) : 0.0},
          {"collisions", collisions},
          {"files", files.size()},
          {"expect_failures", missed},
          {"exit_status", exit_status}};
}

std::string results_document_text(json doc) {
  make_valid_utf8(doc);
  return doc.dump(2) + "\n";
}

std::string results_json_text(const std::vector<ScenarioResult>& rows, const std::optional<ShardInfo>& shard) {
  json doc;
  doc["version"] = 1;
  doc["tool"] = "walkmate-bench " WALKMATE_BENCH_VERSION;
  if (shard) {
    doc["shard"] = {{"index", shard->shard.index}, {"count", shard->shard.count}, {"pairs", shard->pairs}, {"key", shard->key}};
  }
  json list = json::array();
  for (const ScenarioResult& r : rows) list.push_back(row_json(r));
  doc["summary"] = results_summary(list);
  doc["scenarios"] = std::move(list);
  return results_document_text(std::move(doc));
}

void write_results_json(const std::string& path, const std::vector<ScenarioResult>& rows,
                        const std::optional<ShardInfo>& shard) {
  core::write_file_atomically(path, results_json_text(rows, shard));
}

}  // namespace walkmate::bench
