// The HTML report's tables on synthetic rows: rates by category counted right, the campaign
// fields read from the row or derived from its scenario file, every row in the run table, the
// bound on per-run sections, and the per-cycle CSV read back as written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "bench/report_html.hpp"
#include "walkmate/bench/cycles_csv.hpp"
#include "walkmate/bench/html_report.hpp"
#include "walkmate/core/error.hpp"

using namespace walkmate;
using namespace walkmate::bench;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("walkmate_report_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

ReportRow row(const std::string& map, const std::string& mode, const std::string& contact, bool success, int collisions) {
  ReportRow r;
  r.name = map + "_" + mode;
  r.file = r.name + ".yaml";
  r.controller = "shared";
  r.mode = mode;
  r.profile = "steady";
  r.map = map;
  r.contact = contact;
  r.kind = "route";
  r.success = success;
  r.collisions = collisions;
  return r;
}

ReportRow error_row(const std::string& map) {
  ReportRow r = row(map, "assisted", "back", false, 0);
  r.controller.clear();
  r.error = "x.yaml: map: no such file";
  r.expect_met = false;
  return r;
}

const CategoryRate& rate_of(const std::vector<CategoryTable>& tables, const std::string& category, const std::string& value) {
  for (const CategoryTable& t : tables) {
    if (t.category != category) continue;
    for (const CategoryRate& c : t.values) {
      if (c.value == value) return c;
    }
  }
  throw std::runtime_error("no " + category + " = " + value);
}

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

}  // namespace

TEST(HtmlReport, RatesByCategoryCountEveryRow) {
  std::vector<ReportRow> rows = {row("office", "assisted", "back", true, 0),
                                 row("office", "assisted", "neck", false, 2),
                                 row("office", "follow", "none", true, 0),
                                 row("house", "assisted", "back", true, 1),
                                 row("house", "non_assisted", "back", false, 3),
                                 error_row("house")};
  rows[1].expect_met = false;
  const std::vector<CategoryTable> tables = rates_by_category(rows);
  ASSERT_EQ(tables.size(), 6u);

  const CategoryRate& office = rate_of(tables, "map", "office");
  EXPECT_EQ(office.runs, 3);
  EXPECT_EQ(office.errors, 0);
  EXPECT_EQ(office.successes, 2);
  EXPECT_EQ(office.runs_with_collision, 1);
  EXPECT_EQ(office.collisions, 2);
  EXPECT_EQ(office.expect_missed, 1);
  EXPECT_DOUBLE_EQ(office.success_rate(), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(office.collision_rate(), 1.0 / 3.0);

  // The error row counts as a run but not in the rates (they are over runs that ran).
  const CategoryRate& house = rate_of(tables, "map", "house");
  EXPECT_EQ(house.runs, 3);
  EXPECT_EQ(house.errors, 1);
  EXPECT_EQ(house.successes, 1);
  EXPECT_EQ(house.runs_with_collision, 2);
  EXPECT_EQ(house.collisions, 4);
  EXPECT_DOUBLE_EQ(house.success_rate(), 0.5);
  EXPECT_DOUBLE_EQ(house.collision_rate(), 1.0);

  const CategoryRate& assisted = rate_of(tables, "mode", "assisted");
  EXPECT_EQ(assisted.runs, 4);
  EXPECT_EQ(assisted.errors, 1);
  EXPECT_DOUBLE_EQ(assisted.success_rate(), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(assisted.collision_rate(), 2.0 / 3.0);
  EXPECT_EQ(rate_of(tables, "contact", "back").runs, 4);
  EXPECT_EQ(rate_of(tables, "contact", "neck").successes, 0);
  EXPECT_EQ(rate_of(tables, "kind", "route").runs, 6);
  EXPECT_EQ(rate_of(tables, "controller", "unknown").errors, 1);  // the row that could not run

  // Each category's table partitions the rows.
  for (const CategoryTable& t : tables) {
    int runs = 0;
    for (const CategoryRate& c : t.values) runs += c.runs;
    EXPECT_EQ(runs, 6) << t.category;
  }
  const CategoryRate all = overall_rate(rows);
  EXPECT_EQ(all.runs, 6);
  EXPECT_EQ(all.successes, 3);
  EXPECT_DOUBLE_EQ(all.success_rate(), 3.0 / 5.0);
}

TEST(HtmlReport, RowsKeepTheCampaignFieldsTheyCarry) {
  const std::string text = R"({"scenarios": [
    {"name": "a", "file": "nowhere/a.yaml", "mode": "assisted", "profile": "tremor", "controller": "shared",
     "map": "house", "contact": "front_shoulders", "kind": "obstacle", "success": true, "collisions": 0,
     "min_clearance_m": 0.21, "time_s": 40.5, "seed": 7, "expect_met": true, "picture": "a.svg", "sim_speed": 120.0,
     "follow": {"in_band_fraction": 0.9, "band_m": [0.7, 1.5]}}]})";
  const std::vector<ReportRow> rows = report_rows_from_json(text, "results.json");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].map, "house");
  EXPECT_EQ(rows[0].contact, "front_shoulders");
  EXPECT_EQ(rows[0].kind, "obstacle");
  EXPECT_EQ(rows[0].profile, "tremor");
  EXPECT_EQ(rows[0].seed, 7u);
  EXPECT_DOUBLE_EQ(rows[0].min_clearance_m, 0.21);
  EXPECT_DOUBLE_EQ(rows[0].sim_speed, 120.0);
  EXPECT_DOUBLE_EQ(rows[0].in_band_fraction, 0.9);
  EXPECT_DOUBLE_EQ(rows[0].band_min_m, 0.7);
  EXPECT_DOUBLE_EQ(rows[0].band_max_m, 1.5);
  EXPECT_TRUE(std::isnan(rows[0].agreement));  // absent: NaN, shown as a dash
  EXPECT_FALSE(rows[0].failed());
}

TEST(HtmlReport, RowsWithoutCampaignFieldsDeriveThemFromTheScenario) {
  const fs::path dir = temp_dir("fallback");
  {
    std::ofstream f(dir / "pushed.yaml");
    f << "version: 1\nname: pushed\nmap: ../maps/g4s_office.yaml\nstart: {x: 0, y: 0, yaw: 3.14}\nmode: assisted\n"
         "route: [{x: 5, y: 0}]\nuser: {profile: hemiplegic, contact: front_shoulders}\n"
         "obstacles:\n  - {type: box, x: 2, y: 0, yaw: 0, size_x: 0.4, size_y: 0.4}\n";
  }
  {
    std::ofstream f(dir / "follow.yaml");
    f << "version: 1\nname: follow\nmap: house.yaml\nstart: {x: 0, y: 0, yaw: 0}\nmode: follow\n"
         "route: [{x: 5, y: 0}]\nuser: {profile: crutch, start: {x: 1, y: 0}}\n";
  }
  const std::string text = "{\"scenarios\": [{\"name\": \"pushed\", \"file\": \"" + (dir / "pushed.yaml").string() +
                           "\", \"success\": true}, {\"name\": \"follow\", \"file\": \"" + (dir / "follow.yaml").string() +
                           "\", \"success\": true}, {\"name\": \"gone\", \"file\": \"" + (dir / "gone.yaml").string() +
                           "\", \"error\": \"gone.yaml: no such file or folder\"}]}";
  const std::vector<ReportRow> rows = report_rows_from_json(text, "results.json");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].map, "g4s_office");
  EXPECT_EQ(rows[0].contact, "front_shoulders");
  EXPECT_EQ(rows[0].kind, "obstacle");
  EXPECT_EQ(rows[0].mode, "assisted");
  EXPECT_EQ(rows[0].profile, "hemiplegic");
  EXPECT_EQ(rows[1].map, "house");
  EXPECT_EQ(rows[1].contact, "none");
  EXPECT_EQ(rows[1].kind, "follow");
  EXPECT_EQ(rows[2].map, "unknown");
  EXPECT_FALSE(rows[2].ran());
  EXPECT_TRUE(rows[2].failed());
}

TEST(HtmlReport, ABadResultsFileIsAnInputErrorNamingIt) {
  try {
    report_rows_from_json("{\"scenarios\": 3}", "campaign/results.json");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "campaign/results.json");
    EXPECT_EQ(e.key(), "scenarios");
  }
  EXPECT_THROW(report_rows_from_json("{not json", "r.json"), InputError);
}

TEST(HtmlReport, PageHasEveryRowTheFailuresAndEscapedText) {
  std::vector<ReportRow> rows;
  for (int i = 0; i < 7; ++i) rows.push_back(row("office", "assisted", "back", true, 0));
  rows[2].success = false;
  rows[2].name = "<script>alert(1)</script>";
  rows.push_back(error_row("house"));
  HtmlReportOptions options;
  options.max_detailed_runs = 3;
  const std::string page = html_report_text(rows, temp_dir("page").string(), options);
  const std::size_t runs_at = page.find("<table class='sortable' id='runs'>");
  ASSERT_NE(runs_at, std::string::npos);
  const std::string runs_table = page.substr(runs_at, page.find("</table>", runs_at) - runs_at);
  EXPECT_EQ(count_of(runs_table, "<tr"), rows.size() + 1);  // + the header
  EXPECT_EQ(count_of(runs_table, "<tr class='failed'>"), 2u);
  EXPECT_NE(page.find("Failures (2)"), std::string::npos);
  EXPECT_NE(page.find("data-rows-expected='8'"), std::string::npos);
  EXPECT_EQ(page.find("<script>alert(1)"), std::string::npos);
  EXPECT_NE(page.find("&lt;script&gt;alert(1)"), std::string::npos);
  // At most 3 sections: the two failures first, then the first other run.
  EXPECT_NE(page.find("Runs in detail (3 of 8)"), std::string::npos);
  EXPECT_EQ(count_of(page, "<section class='run"), 3u);
  EXPECT_NE(page.find("id='run-2'"), std::string::npos);
  EXPECT_NE(page.find("id='run-7'"), std::string::npos);
  EXPECT_NE(page.find("id='run-0'"), std::string::npos);
  EXPECT_EQ(page.find("id='run-1'"), std::string::npos);
  // Self-contained: nothing is fetched from elsewhere.
  EXPECT_EQ(page.find("http://"), page.find("http://www.w3.org/2000/svg"));
  EXPECT_EQ(page.find("https://"), std::string::npos);
}

TEST(HtmlReport, CyclesCsvReadsBackWhatWasWritten) {
  sim::RunLog log;
  for (int i = 0; i < 5; ++i) {
    sim::StepRecord r;
    r.t = 0.02 * i;
    r.velocity_map = {0.3, 0.4};
    r.push_force = {6.0, -8.0};
    r.compliance = 1.0 - 0.1 * i;
    r.clearance = 0.5 + i;
    r.contact = i == 3;
    r.person_distance = 1.1;
    log.steps.push_back(r);
  }
  const std::string text = cycles_csv_text(log);
  EXPECT_EQ(text.substr(0, text.find('\n')).find("t_s,x_m,y_m,yaw_rad,speed_mps"), 0u);
  const CycleSeries s = parse_cycles_csv(text, "run.cycles.csv");
  ASSERT_EQ(s.t_s.size(), 5u);
  EXPECT_NEAR(s.t_s[4], 0.08, 1e-9);
  EXPECT_NEAR(s.speed_mps[0], 0.5, 1e-9);
  EXPECT_NEAR(s.push_n[1], 10.0, 1e-9);
  EXPECT_NEAR(s.compliance[2], 0.8, 1e-9);
  EXPECT_NEAR(s.clearance_m[4], 4.5, 1e-9);
  EXPECT_TRUE(s.contact[3]);
  EXPECT_FALSE(s.contact[2]);
  EXPECT_NEAR(s.person_distance_m[0], 1.1, 1e-9);

  std::string bad = text;
  bad.replace(bad.find("0.500"), 5, "fast!");
  try {
    parse_cycles_csv(bad, "run.cycles.csv");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "run.cycles.csv");
    EXPECT_EQ(e.value(), "fast!");
    EXPECT_EQ(e.line(), 2);
  }
}

TEST(HtmlReport, PlotsKeepASpikeAndStayBounded) {
  CycleSeries s;
  for (int i = 0; i < 20000; ++i) {
    s.t_s.push_back(0.02 * i);
    s.speed_mps.push_back(0.3);
    s.compliance.push_back(1.0);
    s.push_n.push_back(i == 12345 ? 47.0 : 10.0);
    s.clearance_m.push_back(1.0);
    s.person_distance_m.push_back(0.0);
    s.contact.push_back(i >= 500 && i < 600);
  }
  report::PlotOptions options;
  options.max_buckets = 200;
  const std::string svg = report::cycle_plots_svg(s, options);
  EXPECT_EQ(count_of(svg, "<polyline"), 4u);
  EXPECT_EQ(count_of(svg, "<title>contact</title>"), 1u);
  EXPECT_NE(svg.find(">50</text>"), std::string::npos);  // the push axis ends above the spike
  EXPECT_LT(svg.size(), 40000u);                          // 20000 cycles, a bounded picture
  options.follow = true;
  options.band_min_m = 0.7;
  options.band_max_m = 1.5;
  const std::string follow = report::cycle_plots_svg(s, options);
  EXPECT_EQ(count_of(follow, "<polyline"), 5u);
  EXPECT_EQ(count_of(follow, "<title>follow band</title>"), 1u);
}
