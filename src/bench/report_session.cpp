// The session summary's main figures, read from the <picture>.session.json a run wrote.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "report_html.hpp"

namespace walkmate::bench::report {

namespace {
using nlohmann::json;

std::string figure(const json& j, std::initializer_list<const char*> path, int decimals, const char* unit = "") {
  const json* at = &j;
  for (const char* key : path) {
    if (!at->is_object() || !at->contains(key)) return "&ndash;";
    at = &(*at)[key];
  }
  if (!at->is_number()) return "&ndash;";
  char b[64];
  std::snprintf(b, sizeof b, "%.*f%s", decimals, at->get<double>(), unit);
  return b;
}

std::string names_of(const json& table) {
  std::string out;
  if (!table.is_object()) return out;
  for (const auto& [name, entry] : table.items()) {
    out += (out.empty() ? "" : ", ") + escape(name);
    if (entry.is_object() && entry.contains("count") && entry["count"].is_number()) {
      out += " &times;" + std::to_string(entry["count"].get<long long>());
    }
  }
  return out;
}

}  // namespace

std::string session_summary_html(const std::string& path) {
  json j;
  try {
    std::ifstream f(path);
    if (!f) return "<p class='note'>no session summary (" + escape(path) + " missing)</p>";
    j = json::parse(f);
  } catch (const std::exception& e) {
    return "<p class='note'>session summary unreadable: " + escape(e.what()) + "</p>";
  }
  std::string out = "<table class='facts'>";
  auto row = [&](const char* label, const std::string& value) {
    out += "<tr><th>" + std::string(label) + "</th><td>" + value + "</td></tr>";
  };
  row("walked", figure(j, {"distance_m"}, 1, " m") + " in " + figure(j, {"walking_time_s"}, 0, " s") + " of " +
                    figure(j, {"session_time_s"}, 0, " s"));
  row("mean walking speed", figure(j, {"mean_walking_speed_mps"}, 2, " m/s"));
  row("stops", figure(j, {"stops", "count"}, 0) + ", " + figure(j, {"stops", "total_s"}, 1, " s"));
  row("pushes", figure(j, {"pushes", "count"}, 0) + ", mean " + figure(j, {"pushes", "mean_force_n"}, 1, " N") +
                    ", max " + figure(j, {"pushes", "max_force_n"}, 1, " N"));
  row("takeovers", figure(j, {"takeovers", "count"}, 0) + ", " + figure(j, {"takeovers", "time_s"}, 1, " s") +
                       ", mean R_c " + figure(j, {"takeovers", "mean_compliance"}, 2));
  const std::string safety = j.contains("safety_stops") ? names_of(j["safety_stops"]) : "";
  const std::string faults = j.contains("fault_stops") ? names_of(j["fault_stops"]) : "";
  row("safety stops", safety.empty() ? "none" : safety);
  row("fault stops", faults.empty() ? "none" : faults);
  return out + "</table>";
}

}  // namespace walkmate::bench::report
