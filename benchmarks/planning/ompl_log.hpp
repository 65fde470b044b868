#pragma once
// Writes planning benchmark results in OMPL's benchmark log format (the one
// ompl_benchmark_statistics.py turns into a database for Planner Arena), by filling
// ompl::tools::Benchmark's experiment record and letting OMPL serialise it.
#include <map>
#include <string>
#include <vector>

namespace walkmate::bench {

/// One run's properties; keys carry OMPL's type suffix ("time REAL", "solved BOOLEAN").
using RunProperties = std::map<std::string, std::string>;

struct PlannerRuns {
  std::string name;                 ///< e.g. "walkmate_rrt_connect"
  std::vector<RunProperties> runs;
};

/// Writes one experiment (one map) with its planners to `path`. False on an I/O error.
bool write_ompl_log(const std::string& path, const std::string& experiment, double max_time, unsigned int seed,
                    const std::vector<PlannerRuns>& planners, double total_duration);

}  // namespace walkmate::bench
