#pragma once
// The report a person opens: DIR/index.html, one self-contained file (inline CSS, JS and SVG;
// pictures are links to the files next to it, nothing comes from the network). It holds the
// totals, success and collision rates by map, mode, profile, contact, kind and controller, the
// failures with links to their pictures, the summary table of every run (sortable), and per run
// its picture, session summary and plots over time of speed, R_c, push force and clearance.
//
// Its input is results.json's rows and the output folder (for the per-cycle CSVs and session
// summaries the run wrote there), not a live run, so `run` and a merge of several results.json
// write the same report.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "walkmate/scenario/scenario.hpp"

namespace walkmate::bench {

/// One row of results.json as the report reads it. Figures a row lacks are NaN.
struct ReportRow {
  std::string name, file, controller, mode, profile;
  std::string map;      ///< the row's "map", else the stem of the scenario's map file
  std::string contact;  ///< the row's "contact", else the scenario's (follow mode: "none")
  std::string kind;     ///< the row's "kind", else derived from the scenario (derive_kind)
  std::uint64_t seed = 0;
  std::string error;    ///< empty: it ran
  bool success = false;
  int collisions = 0;
  bool expect_met = true;
  std::vector<std::string> expect_failures;
  double min_clearance_m = 0.0, time_s = 0.0, path_length_m = 0.0, agreement = 0.0;
  double mean_compliance = 0.0, max_speed_mps = 0.0, wall_s = 0.0;
  double sim_speed = 0.0;  ///< simulated / wall-clock time, when results.json has it
  double in_band_fraction = 0.0;  ///< follow mode
  double band_min_m = 0.0, band_max_m = 0.0;  ///< follow mode: the band (0: not given)
  std::string picture;     ///< `<stem>.svg`, relative to the report's folder; empty: none

  bool ran() const { return error.empty(); }
  /// Did not succeed, collided, missed its expect or could not run.
  bool failed() const { return !ran() || !success || collisions > 0 || !expect_met; }
};

/// What a hand-written scenario exercises, for rows without a "kind": "follow_track" or
/// "follow" (follow mode), else "fault" (injected faults), "pedestrian" (moving obstacles),
/// "obstacle" (unmapped boxes or cylinders), "route" (the building only).
std::string derive_kind(const Scenario& s);

/// The rows of a results.json text. Where a row lacks map, contact or kind (older files), they
/// are derived from its scenario file (rows of one file share one read); where that file cannot
/// be read either, they are "unknown". Throws InputError (source names the file) when the text
/// is not JSON or has no "scenarios" array.
std::vector<ReportRow> report_rows_from_json(const std::string& json_text, const std::string& source);

/// Runs and outcomes of the rows sharing one value of a category.
struct CategoryRate {
  std::string value;
  int runs = 0;                 ///< rows, including those that could not run
  int errors = 0;               ///< rows that could not run
  int successes = 0;
  int runs_with_collision = 0;  ///< ran with one contact episode or more
  int collisions = 0;           ///< contact episodes, summed
  int expect_missed = 0;
  double success_rate() const { return runs > errors ? static_cast<double>(successes) / (runs - errors) : 0.0; }
  double collision_rate() const { return runs > errors ? static_cast<double>(runs_with_collision) / (runs - errors) : 0.0; }
};

struct CategoryTable {
  std::string category;              ///< "map", "mode", "profile", "contact", "kind", "controller"
  std::vector<CategoryRate> values;  ///< sorted by value
};

/// One table per category over every row (rates over the rows that ran).
std::vector<CategoryTable> rates_by_category(const std::vector<ReportRow>& rows);
/// The same counts over all rows (value "all").
CategoryRate overall_rate(const std::vector<ReportRow>& rows);

struct HtmlReportOptions {
  /// Per-run sections (picture, session summary, plots) for at most this many runs: every run
  /// of a small suite; in a campaign the failures first, then the others in table order. The
  /// tables and rates always cover every row.
  std::size_t max_detailed_runs = 100;
  std::string title = "walkmate benchmark report";
};

/// The page's HTML. dir: the folder holding the rows' pictures, session summaries and cycle
/// CSVs (a missing file is said so on the page, never an error).
std::string html_report_text(const std::vector<ReportRow>& rows, const std::string& dir,
                             const HtmlReportOptions& options = {});
/// Reads dir/results.json and writes dir/index.html; returns the path written. Throws
/// InputError for a bad results.json, std::runtime_error when index.html cannot be written.
std::string write_html_report(const std::string& dir, const HtmlReportOptions& options = {});

}  // namespace walkmate::bench
