#pragma once
// A run's per-cycle record as CSV (<picture>.cycles.csv next to its picture): what the report's
// plots are drawn from and what a person can load into a spreadsheet. The header names each
// column with its unit (t_s, speed_mps, push_n, ...); values are the simulator's ground truth
// (StepRecord), except compliance, clearance_estimate_m and status, which are the controller's.
#include <string>
#include <vector>

#include "walkmate/sim/simulation.hpp"

namespace walkmate::bench {

/// The CSV text: a header line, then one line per cycle.
std::string cycles_csv_text(const sim::RunLog& log);
/// Writes cycles_csv_text() to path. Throws std::runtime_error when the file cannot be written.
void write_cycles_csv(const std::string& path, const sim::RunLog& log);

/// The columns the report plots, read back from a cycles CSV.
struct CycleSeries {
  std::vector<double> t_s;
  std::vector<double> speed_mps;         ///< true planar speed of the base
  std::vector<double> compliance;        ///< R_c the controller used
  std::vector<double> push_n;            ///< magnitude of the true push (0 without contact)
  std::vector<double> clearance_m;       ///< true clearance of the footprint
  std::vector<double> person_distance_m; ///< follow mode: footprint to the person's body
  std::vector<bool> contact;             ///< the footprint touches something
};

/// Reads the columns above by their header names (other columns are ignored, so the file may
/// gain columns). Throws InputError naming the file, the line and the value on a bad file.
CycleSeries read_cycles_csv(const std::string& path);
CycleSeries parse_cycles_csv(const std::string& text, const std::string& path);

}  // namespace walkmate::bench
