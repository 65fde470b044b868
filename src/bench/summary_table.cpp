// The summary table printed after a run: one line per row, then totals; with several seeds per
// scenario (--seeds), the rows show their seed and each scenario gets a line over its seeds.
#include <cstdio>
#include <map>
#include <string>
#include <utility>

#include "walkmate/bench/runner.hpp"

namespace walkmate::bench {

std::string summary_table(const std::vector<ScenarioResult>& rows) {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line, "%-34s %-13s %-12s %-7s %4s %7s %7s %6s %6s %7s  %s\n", "scenario", "controller",
                "profile", "success", "coll", "clear_m", "time_s", "agree", "vmax", "p99_us", "expect");
  out += line;
  struct OverSeeds {
    int runs = 0, successes = 0, collisions = 0;
  };
  std::map<std::pair<std::string, std::string>, OverSeeds> over_seeds;  // (name, controller)
  for (const ScenarioResult& r : rows) {
    if (r.metrics) ++over_seeds[{r.name, r.controller}].runs;
  }
  int ok = 0, ran = 0, errors = 0, coll = 0, missed = 0;
  for (const ScenarioResult& r : rows) {
    if (r.error) {
      ++errors;
      std::snprintf(line, sizeof line, "%-34.34s ERROR: %s\n", r.name.c_str(), r.error->c_str());
      out += line;
      continue;
    }
    const RunMetrics& m = *r.metrics;
    ++ran;
    ok += m.success ? 1 : 0;
    coll += m.collisions;
    const bool met = r.expect_failures.empty();
    missed += met ? 0 : 1;
    std::string expect = !r.has_expect ? "-" : met ? "met" : "MISSED: " + r.expect_failures.front();
    OverSeeds& o = over_seeds[{r.name, r.controller}];
    const std::string name = o.runs > 1 ? r.name + " #" + std::to_string(r.seed) : r.name;
    o.successes += m.success ? 1 : 0;
    o.collisions += m.collisions;
    std::snprintf(line, sizeof line, "%-34.34s %-13.13s %-12.12s %-7s %4d %7.2f %7.1f %6.2f %6.2f %7.0f  %s\n",
                  name.c_str(), r.controller.c_str(), r.profile.c_str(), m.success ? "yes" : "no", m.collisions,
                  m.min_clearance_m, m.time_s, m.agreement, m.max_speed_mps, m.cycle_us.p99, expect.c_str());
    out += line;
  }
  for (const auto& [key, o] : over_seeds) {
    if (o.runs < 2) continue;
    std::snprintf(line, sizeof line, "over %d seeds: %-34.34s %-13.13s success %d/%d, %d collision episode(s)\n", o.runs,
                  key.first.c_str(), key.second.c_str(), o.successes, o.runs, o.collisions);
    out += line;
  }
  std::snprintf(line, sizeof line, "%d row(s): %d ran, %d succeeded, %d collision episode(s), %d missed expect, %d error(s)\n",
                static_cast<int>(rows.size()), ran, ok, coll, missed, errors);
  out += line;
  return out;
}

}  // namespace walkmate::bench
