#pragma once
// Pieces of the HTML report (html_report.cpp assembles them), each in its own file.
#include <string>

#include "walkmate/bench/cycles_csv.hpp"

namespace walkmate::bench::report {

/// Text made safe inside HTML elements and quoted attributes.
std::string escape(const std::string& text);

struct PlotOptions {
  bool follow = false;                ///< add the person's distance, with the band shaded
  double band_min_m = 0.0, band_max_m = 0.0;  ///< the follow band (both 0: not shaded)
  std::size_t max_buckets = 240;
};

/// Plots over time of one run (speed, R_c, push force, clearance; the person's distance in
/// follow mode), as an inline SVG; contact episodes shaded red. Each series is reduced to the
/// minimum and maximum of each of at most max_buckets time buckets, so spikes stay visible.
std::string cycle_plots_svg(const CycleSeries& series, const PlotOptions& options);

/// The session summary's figures (walking, pushes, takeovers, stops, safety stops) from a
/// <picture>.session.json, as an HTML table; a file that cannot be read is said so.
std::string session_summary_html(const std::string& session_json_path);

/// The page's stylesheet and scripts. The head script records every window error and failed
/// load before anything else runs; the body script sorts tables, filters the run table and
/// writes its checks (errors, rows shown, the sort self-test on #selftest) into #report-check.
const char* page_css();
const char* head_script();
const char* body_script();

}  // namespace walkmate::bench::report
