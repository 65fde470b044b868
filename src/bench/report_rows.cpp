// results.json's rows as the report reads them, with the campaign fields (map, contact, kind)
// taken from the row when it has them and derived from its scenario file otherwise.
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "walkmate/bench/html_report.hpp"
#include "walkmate/core/error.hpp"

namespace walkmate::bench {

namespace {
using nlohmann::json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct ScenarioFacts {
  std::string map, contact, kind, mode, profile;
};

ScenarioFacts facts_of(const Scenario& s) {
  ScenarioFacts f;
  f.map = std::filesystem::path(s.map).stem().string();
  f.contact = s.mode == ControlMode::follow ? "none" : to_string(s.user.contact);
  f.kind = derive_kind(s);
  f.mode = to_string(s.mode);
  f.profile = to_string(s.user.profile);
  return f;
}

// Reads each scenario file once (a campaign's seeds share their file); unreadable: nullopt.
class ScenarioFactsCache {
 public:
  const std::optional<ScenarioFacts>& get(const std::string& file) {
    auto it = cache_.find(file);
    if (it != cache_.end()) return it->second;
    std::optional<ScenarioFacts> f;
    try {
      f = facts_of(load_scenario(file));
    } catch (const std::exception&) {  // the row says "unknown"; its own error says why
    }
    return cache_.emplace(file, std::move(f)).first->second;
  }

 private:
  std::map<std::string, std::optional<ScenarioFacts>> cache_;
};

std::string text_of(const json& row, const char* key) {
  const auto it = row.find(key);
  return it != row.end() && it->is_string() ? it->get<std::string>() : std::string();
}

double number_of(const json& row, const char* key) {
  const auto it = row.find(key);
  return it != row.end() && it->is_number() ? it->get<double>() : kNaN;
}

}  // namespace

std::string derive_kind(const Scenario& s) {
  if (s.mode == ControlMode::follow) return s.user.track ? "follow_track" : "follow";
  if (!s.faults.empty()) return "fault";
  bool moving = false, fixed = false;
  for (const ObstacleSpec& o : s.obstacles) (o.type == ObstacleSpec::Type::moving ? moving : fixed) = true;
  if (moving) return "pedestrian";
  if (fixed) return "obstacle";
  return "route";
}

std::vector<ReportRow> report_rows_from_json(const std::string& json_text, const std::string& source) {
  json doc;
  try {
    doc = json::parse(json_text);
  } catch (const json::parse_error& e) {
    throw InputError(source, "", "", std::string("not JSON: ") + e.what());
  }
  if (!doc.is_object() || !doc.contains("scenarios") || !doc["scenarios"].is_array()) {
    throw InputError(source, "scenarios", "", "expected an array of rows");
  }
  ScenarioFactsCache facts;
  std::vector<ReportRow> rows;
  for (const json& j : doc["scenarios"]) {
    if (!j.is_object()) throw InputError(source, "scenarios[" + std::to_string(rows.size()) + "]", j.dump(), "expected an object");
    ReportRow r;
    r.name = text_of(j, "name");
    r.file = text_of(j, "file");
    r.controller = text_of(j, "controller");
    r.mode = text_of(j, "mode");
    r.profile = text_of(j, "profile");
    r.map = text_of(j, "map");
    r.contact = text_of(j, "contact");
    r.kind = text_of(j, "kind");
    r.error = text_of(j, "error");
    r.picture = text_of(j, "picture");
    if (j.contains("seed") && j["seed"].is_number_unsigned()) r.seed = j["seed"].get<std::uint64_t>();
    r.success = j.value("success", false);
    r.collisions = j.contains("collisions") && j["collisions"].is_number_integer() ? j["collisions"].get<int>() : 0;
    r.expect_met = j.value("expect_met", r.error.empty());
    if (j.contains("expect_failures") && j["expect_failures"].is_array()) {
      for (const json& e : j["expect_failures"]) {
        if (e.is_string()) r.expect_failures.push_back(e.get<std::string>());
      }
    }
    r.min_clearance_m = number_of(j, "min_clearance_m");
    r.time_s = number_of(j, "time_s");
    r.path_length_m = number_of(j, "path_length_m");
    r.agreement = number_of(j, "agreement");
    r.mean_compliance = number_of(j, "mean_compliance");
    r.max_speed_mps = number_of(j, "max_speed_mps");
    r.wall_s = number_of(j, "wall_s");
    r.sim_speed = number_of(j, "sim_speed");
    r.in_band_fraction = kNaN;
    if (j.contains("follow") && j["follow"].is_object()) {
      const json& f = j["follow"];
      r.in_band_fraction = number_of(f, "in_band_fraction");
      if (f.contains("band_m") && f["band_m"].is_array() && f["band_m"].size() == 2 && f["band_m"][0].is_number() &&
          f["band_m"][1].is_number()) {
        r.band_min_m = f["band_m"][0].get<double>();
        r.band_max_m = f["band_m"][1].get<double>();
      }
    }
    if (r.map.empty() || r.contact.empty() || r.kind.empty() || r.mode.empty() || r.profile.empty()) {
      const std::optional<ScenarioFacts>& f = facts.get(r.file);
      auto fill = [&](std::string& field, const std::string ScenarioFacts::*fact) {
        if (field.empty()) field = f ? (*f).*fact : "unknown";
      };
      fill(r.map, &ScenarioFacts::map);
      fill(r.contact, &ScenarioFacts::contact);
      fill(r.kind, &ScenarioFacts::kind);
      fill(r.mode, &ScenarioFacts::mode);
      fill(r.profile, &ScenarioFacts::profile);
    }
    rows.push_back(std::move(r));
  }
  return rows;
}

}  // namespace walkmate::bench
