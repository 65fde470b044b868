// The summary table printed after a run: one line per row, then totals.
#include <cstdio>
#include <string>

#include "walkmate/bench/runner.hpp"

namespace walkmate::bench {

std::string summary_table(const std::vector<ScenarioResult>& rows) {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line, "%-34s %-13s %-12s %-7s %4s %7s %7s %6s %6s %7s  %s\n", "scenario", "controller",
                "profile", "success", "coll", "clear_m", "time_s", "agree", "vmax", "p99_us", "expect");
  out += line;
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
    std::snprintf(line, sizeof line, "%-34.34s %-13.13s %-12.12s %-7s %4d %7.2f %7.1f %6.2f %6.2f %7.0f  %s\n",
                  r.name.c_str(), r.controller.c_str(), r.profile.c_str(), m.success ? "yes" : "no", m.collisions,
                  m.min_clearance_m, m.time_s, m.agreement, m.max_speed_mps, m.cycle_us.p99, expect.c_str());
    out += line;
  }
  std::snprintf(line, sizeof line, "%d row(s): %d ran, %d succeeded, %d collision episode(s), %d missed expect, %d error(s)\n",
                static_cast<int>(rows.size()), ran, ok, coll, missed, errors);
  out += line;
  return out;
}

}  // namespace walkmate::bench
