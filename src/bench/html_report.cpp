// Assembles index.html from the report's rows: totals, rates by category, failures, the run
// table and the per-run sections (see html_report.hpp for what goes where and why).
#include "walkmate/bench/html_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "report_html.hpp"
#include "walkmate/core/error.hpp"

namespace walkmate::bench {

namespace {
namespace fs = std::filesystem;
using report::escape;

std::string fixed(double v, int decimals) {
  if (!std::isfinite(v)) return "&ndash;";
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

// A numeric cell: shown rounded, sorted by the exact value (missing: sorted last).
std::string num_cell(double v, int decimals) {
  char b[64];
  if (std::isfinite(v)) {
    std::snprintf(b, sizeof b, "%.6g", v);
  } else {
    b[0] = '\0';
  }
  return std::string("<td class='n' data-v='") + b + "'>" + fixed(v, decimals) + "</td>";
}

std::string int_cell(long long v) {
  return "<td class='n' data-v='" + std::to_string(v) + "'>" + std::to_string(v) + "</td>";
}

std::string text_cell(const std::string& v) { return "<td>" + escape(v) + "</td>"; }

std::string percent(double fraction) { return fixed(100.0 * fraction, 1) + " %"; }

std::string rate_cell(double fraction, bool collision) {
  char w[32];
  std::snprintf(w, sizeof w, "%.0f", 60.0 * std::clamp(fraction, 0.0, 1.0));
  char v[32];
  std::snprintf(v, sizeof v, "%.6g", fraction);
  return std::string("<td class='n' data-v='") + v + "'>" + percent(fraction) + "<span class='bar" +
         (collision ? " c" : "") + "' style='width:" + w + "px'></span></td>";
}

std::string stem_of(const std::string& picture) {
  return picture.size() > 4 && picture.compare(picture.size() - 4, 4, ".svg") == 0 ? picture.substr(0, picture.size() - 4)
                                                                                   : picture;
}

// The files a run wrote next to the report, those that exist.
struct RunFiles {
  std::string picture, session_svg, session_json, cycles;
};

RunFiles files_of(const ReportRow& r, const fs::path& dir) {
  RunFiles f;
  if (r.picture.empty()) return f;
  const std::string stem = stem_of(r.picture);
  auto present = [&](const std::string& name) { return fs::exists(dir / name) ? name : std::string(); };
  f.picture = present(r.picture);
  f.session_svg = present(stem + ".session.svg");
  f.session_json = present(stem + ".session.json");
  f.cycles = present(stem + ".cycles.csv");
  return f;
}

std::string link(const std::string& file, const std::string& label) {
  return file.empty() ? "" : "<a href='" + escape(file) + "'>" + label + "</a>";
}

std::string files_cell(const RunFiles& f) {
  std::string out;
  for (const std::string& l : {link(f.picture, "picture"), link(f.session_svg, "session"), link(f.cycles, "csv")}) {
    if (!l.empty()) out += (out.empty() ? "" : " &middot; ") + l;
  }
  return "<td>" + (out.empty() ? std::string("&ndash;") : out) + "</td>";
}

std::string why_failed(const ReportRow& r) {
  if (!r.ran()) return "could not run: " + r.error;
  std::vector<std::string> why;
  if (!r.success) why.push_back(r.expect_met ? "not successful (expect met)" : "not successful");
  if (r.collisions > 0) why.push_back(std::to_string(r.collisions) + (r.collisions == 1 ? " collision" : " collisions"));
  for (const std::string& e : r.expect_failures) why.push_back("expect: " + e);
  std::string out;
  for (const std::string& w : why) out += (out.empty() ? "" : "; ") + w;
  return out;
}

std::string run_title(const ReportRow& r) {
  std::string t = r.name;
  if (!r.controller.empty()) t += " (" + r.controller + ")";
  return t + ", seed " + std::to_string(r.seed);
}

// Which runs get a section of their own: all when they fit, else the failures first.
std::vector<std::size_t> detailed_runs(const std::vector<ReportRow>& rows, std::size_t limit) {
  std::vector<std::size_t> chosen;
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t i = 0; i < rows.size() && chosen.size() < limit; ++i) {
      if (rows[i].failed() == (pass == 0)) chosen.push_back(i);
    }
  }
  if (rows.size() <= limit) std::sort(chosen.begin(), chosen.end());
  return chosen;
}

void totals_html(std::string& out, const std::vector<ReportRow>& rows) {
  const CategoryRate all = overall_rate(rows);
  std::set<std::string> files;
  std::vector<double> speeds;
  for (const ReportRow& r : rows) {
    files.insert(r.file);
    if (std::isfinite(r.sim_speed)) speeds.push_back(r.sim_speed);
  }
  auto box = [&](const std::string& value, const std::string& label, const char* cls) {
    out += std::string("<div class='") + cls + "'><b>" + value + "</b>" + label + "</div>";
  };
  out += "<div class='totals'>";
  box(std::to_string(all.runs), "runs of " + std::to_string(files.size()) + " scenario files", "");
  box(percent(all.success_rate()), std::to_string(all.successes) + " successes", all.successes == all.runs ? "good" : "");
  box(std::to_string(all.runs_with_collision), "runs with a collision (" + std::to_string(all.collisions) + " contact episode(s))",
      all.runs_with_collision > 0 ? "bad" : "good");
  box(std::to_string(all.expect_missed), "missed their expect", all.expect_missed > 0 ? "bad" : "good");
  box(std::to_string(all.errors), "could not run", all.errors > 0 ? "bad" : "good");
  if (!speeds.empty()) {
    std::nth_element(speeds.begin(), speeds.begin() + static_cast<std::ptrdiff_t>(speeds.size() / 2), speeds.end());
    box(fixed(speeds[speeds.size() / 2], 0) + "&times;", "median simulation speed (real time)", "");
  }
  out += "</div>\n";
}

void rates_html(std::string& out, const std::vector<ReportRow>& rows) {
  out += "<h2 id='rates'>Success and collision rates</h2>\n<p class='note'>Rates are over the runs that ran; "
         "a collision run has one contact episode or more.</p>\n<div class='rates'>\n";
  for (const CategoryTable& t : rates_by_category(rows)) {
    out += "<div><h3>by " + escape(t.category) + "</h3><table class='sortable' id='rates-" + escape(t.category) +
           "'><thead><tr><th>" + escape(t.category) +
           "</th><th class='n'>runs</th><th class='n'>success</th><th class='n'>collision runs</th>"
           "<th class='n'>episodes</th><th class='n'>expect missed</th><th class='n'>errors</th></tr></thead><tbody>\n";
    for (const CategoryRate& c : t.values) {
      out += "<tr>" + text_cell(c.value) + int_cell(c.runs) + rate_cell(c.success_rate(), false) +
             rate_cell(c.collision_rate(), true) + int_cell(c.collisions) + int_cell(c.expect_missed) +
             int_cell(c.errors) + "</tr>\n";
    }
    out += "</tbody></table></div>\n";
  }
  out += "</div>\n";
}

void failures_html(std::string& out, const std::vector<ReportRow>& rows, const std::vector<RunFiles>& files,
                   const std::vector<bool>& detailed) {
  std::size_t n = 0;
  for (const ReportRow& r : rows) n += r.failed() ? 1 : 0;
  out += "<h2 id='failures'>Failures (" + std::to_string(n) + ")</h2>\n";
  if (n == 0) {
    out += "<p>Every run succeeded without a collision and met its expect.</p>\n";
    return;
  }
  out += "<p class='note'>Runs that did not succeed, collided, missed their expect or could not run.</p>\n"
         "<div class='wrap'><table class='sortable' id='failures-table'><thead><tr><th class='n'>#</th><th>scenario</th>"
         "<th>controller</th><th class='n'>seed</th><th>map</th><th>mode</th><th>contact</th><th>why</th>"
         "<th>files</th></tr></thead><tbody>\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const ReportRow& r = rows[i];
    if (!r.failed()) continue;
    const std::string name = detailed[i] ? "<a href='#run-" + std::to_string(i) + "'>" + escape(r.name) + "</a>" : escape(r.name);
    out += "<tr>" + int_cell(static_cast<long long>(i)) + "<td>" + name + "</td>" + text_cell(r.controller) +
           int_cell(static_cast<long long>(r.seed)) + text_cell(r.map) + text_cell(r.mode) + text_cell(r.contact) +
           "<td style='white-space:normal'>" + escape(why_failed(r)) + "</td>" + files_cell(files[i]) + "</tr>\n";
  }
  out += "</tbody></table></div>\n";
}

void runs_table_html(std::string& out, const std::vector<ReportRow>& rows, const std::vector<RunFiles>& files,
                     const std::vector<bool>& detailed) {
  const bool speeds = std::any_of(rows.begin(), rows.end(), [](const ReportRow& r) { return std::isfinite(r.sim_speed); });
  out += "<h2 id='all-runs'>All runs (" + std::to_string(rows.size()) + ")</h2>\n"
         "<p class='note'>Click a column header to sort; the scenario links to the run's section.</p>\n"
         "<div id='runs-controls'><input type='search' id='runs-filter' placeholder='filter: any text in the row'> "
         "<label><input type='checkbox' id='runs-failed'> failures only</label> <span id='runs-shown' class='note'></span></div>\n"
         "<div class='wrap'><table class='sortable' id='runs'><thead><tr><th class='n'>#</th><th>scenario</th><th>controller</th>"
         "<th class='n'>seed</th><th>mode</th><th>profile</th><th>map</th><th>contact</th><th>kind</th><th>success</th>"
         "<th class='n'>collisions</th><th class='n'>min clear (m)</th><th class='n'>time (s)</th><th class='n'>path (m)</th>"
         "<th class='n'>agreement</th><th class='n'>mean R_c</th><th class='n'>v max (m/s)</th>";
  if (speeds) out += "<th class='n'>sim speed</th>";
  out += "<th>expect</th><th>files</th></tr></thead><tbody>\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const ReportRow& r = rows[i];
    const std::string name = detailed[i] ? "<a href='#run-" + std::to_string(i) + "'>" + escape(r.name) + "</a>" : escape(r.name);
    out += std::string("<tr") + (r.failed() ? " class='failed'" : "") + ">" + int_cell(static_cast<long long>(i)) + "<td>" +
           name + "</td>" + text_cell(r.controller) + int_cell(static_cast<long long>(r.seed)) + text_cell(r.mode) +
           text_cell(r.profile) + text_cell(r.map) + text_cell(r.contact) + text_cell(r.kind);
    if (!r.ran()) {
      const int span = speeds ? 9 : 8;
      out += "<td class='no'>error</td><td colspan='" + std::to_string(span) + "' style='white-space:normal'>" +
             escape(r.error) + "</td>";
    } else {
      out += std::string("<td class='") + (r.success ? "yes'>yes" : "no'>no") + "</td>" + int_cell(r.collisions) +
             num_cell(r.min_clearance_m, 2) + num_cell(r.time_s, 1) + num_cell(r.path_length_m, 1) +
             num_cell(r.agreement, 2) + num_cell(r.mean_compliance, 2) + num_cell(r.max_speed_mps, 2);
      if (speeds) out += num_cell(r.sim_speed, 0);
      out += r.expect_met ? "<td class='yes'>met</td>" : "<td class='no'>missed</td>";
    }
    out += files_cell(files[i]) + "</tr>\n";
  }
  out += "</tbody></table></div>\n";
}

void run_section_html(std::string& out, std::size_t index, const ReportRow& r, const RunFiles& f, const fs::path& dir) {
  out += std::string("<section class='run") + (r.failed() ? " failed" : "") + "' id='run-" + std::to_string(index) +
         "'>\n<h3>#" + std::to_string(index) + " " + escape(run_title(r)) + "</h3>\n<p>" + escape(r.mode) + ", " +
         escape(r.profile) + ", contact " + escape(r.contact) + ", map " + escape(r.map) + ", kind " + escape(r.kind) +
         ". ";
  if (!r.ran()) {
    out += "<b>Could not run:</b> " + escape(r.error) + "</p>\n</section>\n";
    return;
  }
  out += std::string(r.success ? "Succeeded" : "<b>Did not succeed</b>") + ", " + std::to_string(r.collisions) +
         " collision episode(s), min clearance " + fixed(r.min_clearance_m, 2) + " m, " + fixed(r.time_s, 1) + " s, " +
         fixed(r.path_length_m, 1) + " m driven, agreement " + fixed(r.agreement, 2) + ".";
  if (std::isfinite(r.in_band_fraction)) out += " In the follow band " + percent(r.in_band_fraction) + " of the time.";
  if (r.failed()) out += " <b>" + escape(why_failed(r)) + "</b>";
  out += "</p>\n<div class='run-body'>\n";
  if (!f.picture.empty()) {
    out += "<a href='" + escape(f.picture) + "'><img loading='lazy' alt='the run on its map' src='" + escape(f.picture) +
           "'></a>\n";
  } else {
    out += "<p class='note'>no picture</p>\n";
  }
  out += "<div>";
  if (!f.session_svg.empty()) {
    out += "<a href='" + escape(f.session_svg) + "'><img loading='lazy' alt='session summary' src='" +
           escape(f.session_svg) + "'></a>";
  }
  out += report::session_summary_html((dir / (stem_of(r.picture) + ".session.json")).string()) + "</div>\n";
  if (f.cycles.empty()) {
    out += "<p class='note'>no per-cycle data (" + escape(stem_of(r.picture)) + ".cycles.csv)</p>\n";
  } else {
    try {
      report::PlotOptions plot;
      plot.follow = r.mode == "follow";
      plot.band_min_m = r.band_min_m;
      plot.band_max_m = r.band_max_m;
      out += report::cycle_plots_svg(read_cycles_csv((dir / f.cycles).string()), plot) + "\n";
    } catch (const std::exception& e) {
      out += "<p class='note'>per-cycle data unreadable: " + escape(e.what()) + "</p>\n";
    }
  }
  out += "</div>\n</section>\n";
}

}  // namespace

std::string report::escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string html_report_text(const std::vector<ReportRow>& rows, const std::string& dir, const HtmlReportOptions& options) {
  const fs::path folder(dir);
  std::vector<RunFiles> files;
  files.reserve(rows.size());
  for (const ReportRow& r : rows) files.push_back(files_of(r, folder));
  const std::vector<std::size_t> chosen = detailed_runs(rows, options.max_detailed_runs);
  std::vector<bool> detailed(rows.size(), false);
  for (std::size_t i : chosen) detailed[i] = true;

  std::string out = "<!DOCTYPE html>\n<html lang='en'>\n<head>\n<meta charset='utf-8'>\n"
                    "<meta name='viewport' content='width=device-width, initial-scale=1'>\n<title>" +
                    escape(options.title) + "</title>\n<script>" + report::head_script() + "</script>\n<style>" +
                    report::page_css() + "</style>\n</head>\n<body>\n<h1>" + escape(options.title) + "</h1>\n" +
                    "<p class='note'>walkmate-bench " WALKMATE_BENCH_VERSION
                    " &middot; results.json and the files linked here sit next to this page.</p>\n"
                    "<nav><a href='#rates'>rates</a><a href='#failures'>failures</a><a href='#all-runs'>all runs</a>"
                    "<a href='#details'>runs in detail</a></nav>\n";
  totals_html(out, rows);
  rates_html(out, rows);
  failures_html(out, rows, files, detailed);
  runs_table_html(out, rows, files, detailed);
  out += "<h2 id='details'>Runs in detail (" + std::to_string(chosen.size()) + " of " + std::to_string(rows.size()) +
         ")</h2>\n<p class='note'>Each run's picture (the driven path coloured by R_c, green 1 to red 0), its session "
         "summary and its plots over time (red bands: contact). A report shows at most " +
         std::to_string(options.max_detailed_runs) +
         " runs here: every run when they fit, otherwise the failures first, then the other runs in table order; "
         "every run's picture, session summary and per-cycle CSV are linked in the table above.</p>\n";
  for (std::size_t i : chosen) run_section_html(out, i, rows[i], files[i], folder);
  out += "<div id='report-check' hidden data-rows-expected='" + std::to_string(rows.size()) + "'></div>\n<script>" +
         report::body_script() + "</script>\n</body>\n</html>\n";
  return out;
}

std::string write_html_report(const std::string& dir, const HtmlReportOptions& options) {
  const fs::path json_path = fs::path(dir) / "results.json";
  std::ifstream in(json_path);
  if (!in) throw InputError(json_path.string(), "", "", "cannot open for reading");
  std::ostringstream text;
  text << in.rdbuf();
  const std::vector<ReportRow> rows = report_rows_from_json(text.str(), json_path.string());
  const std::string page = html_report_text(rows, dir, options);
  const std::string path = (fs::path(dir) / "index.html").string();
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot open for writing");
  out << page;
  if (!out) throw std::runtime_error(path + ": write failed");
  return path;
}

}  // namespace walkmate::bench
