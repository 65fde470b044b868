// Success and collision rates of the report's rows by category (map, mode, profile, ...).
#include <map>

#include "walkmate/bench/html_report.hpp"

namespace walkmate::bench {

namespace {

void count(CategoryRate& c, const ReportRow& r) {
  ++c.runs;
  if (!r.ran()) {
    ++c.errors;
    return;
  }
  if (r.success) ++c.successes;
  if (r.collisions > 0) ++c.runs_with_collision;
  c.collisions += r.collisions;
  if (!r.expect_met) ++c.expect_missed;
}

CategoryTable table_of(const std::vector<ReportRow>& rows, const std::string& category,
                       const std::string ReportRow::*field) {
  std::map<std::string, CategoryRate> by_value;
  for (const ReportRow& r : rows) {
    const std::string value = (r.*field).empty() ? "unknown" : r.*field;  // e.g. the controller of a row that could not run
    CategoryRate& c = by_value[value];
    c.value = value;
    count(c, r);
  }
  CategoryTable t;
  t.category = category;
  for (auto& [value, rate] : by_value) t.values.push_back(rate);
  return t;
}

}  // namespace

std::vector<CategoryTable> rates_by_category(const std::vector<ReportRow>& rows) {
  return {table_of(rows, "map", &ReportRow::map),         table_of(rows, "mode", &ReportRow::mode),
          table_of(rows, "profile", &ReportRow::profile), table_of(rows, "contact", &ReportRow::contact),
          table_of(rows, "kind", &ReportRow::kind),       table_of(rows, "controller", &ReportRow::controller)};
}

CategoryRate overall_rate(const std::vector<ReportRow>& rows) {
  CategoryRate c;
  c.value = "all";
  for (const ReportRow& r : rows) count(c, r);
  return c;
}

}  // namespace walkmate::bench
