#pragma once
// A picture of one run that a person can open in a browser: the map around the run (free,
// occupied, unknown), the route, the scenario's obstacles (moving ones with their waypoint
// paths), the person's path, and the driven path coloured by R_c where the controller cut in
// (green at full compliance through red at none), contact episodes marked.
#include <string>

#include "walkmate/bench/metrics.hpp"
#include "walkmate/sim/simulation.hpp"

namespace walkmate::bench {

/// The SVG text. title: the first line written on the picture.
std::string run_svg(const sim::Simulation& sim, const sim::RunLog& log, const RunMetrics& m, const std::string& title);
/// Writes run_svg() to path. Throws std::runtime_error when the file cannot be written.
void write_run_svg(const std::string& path, const sim::Simulation& sim, const sim::RunLog& log, const RunMetrics& m,
                   const std::string& title);

}  // namespace walkmate::bench
