#include "ompl_log.hpp"

#include <fstream>
#include <sstream>

#include <unistd.h>

#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/config.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Time.h>

namespace walkmate::bench {
namespace {

// Benchmark keeps its record protected; a subclass fills it so the file comes from OMPL's own
// writer (the format then matches what Planner Arena's importer expects exactly).
class RecordedBenchmark : public ompl::tools::Benchmark {
 public:
  RecordedBenchmark(ompl::geometric::SimpleSetup& setup, const std::string& name) : Benchmark(setup, name) {}
  CompleteExperiment& record() { return exp_; }
};

}  // namespace

bool write_ompl_log(const std::string& path, const std::string& experiment, double max_time, unsigned int seed,
                    const std::vector<PlannerRuns>& planners, double total_duration) {
  auto space = std::make_shared<ompl::base::SE2StateSpace>();
  ompl::base::RealVectorBounds b(2);
  b.setLow(0.0), b.setHigh(1.0);
  space->setBounds(b);
  ompl::geometric::SimpleSetup setup(space);
  RecordedBenchmark bench(setup, experiment);
  auto& e = bench.record();
  e.name = experiment;
  e.maxTime = max_time;
  e.maxMem = 4096.0;
  e.runCount = planners.empty() ? 0u : static_cast<unsigned int>(planners.front().runs.size());
  e.startTime = ompl::time::now();
  e.totalDuration = total_duration;
  e.setupInfo = "walkmate PathPlanner on a DistanceField (SE(2), Pepper footprint)";
  e.seed = seed;
  char host[256] = {};
  e.host = gethostname(host, sizeof(host) - 1) == 0 ? host : "unknown";
  e.cpuInfo = "";
  for (const PlannerRuns& p : planners) {
    ompl::tools::Benchmark::PlannerExperiment pe;
    pe.name = p.name;
    pe.runs = p.runs;
    e.planners.push_back(pe);
  }
  std::ostringstream text;
  if (!bench.saveResultsToStream(text)) return false;
  // Debian's OMPL 1.5.2 is built with an empty OMPL_VERSION, so the writer's first line reads
  // "OMPL version " and Planner Arena would show the version as "version": put the number in.
  std::string log = text.str();
  const std::string first = "OMPL version \n";
  if (log.compare(0, first.size(), first) == 0) {
    log.replace(0, first.size(), "OMPL version " + std::to_string(OMPL_MAJOR_VERSION) + "." +
                                     std::to_string(OMPL_MINOR_VERSION) + "." + std::to_string(OMPL_PATCH_VERSION) + "\n");
  }
  std::ofstream out(path);
  if (!out) return false;
  out << log;
  return static_cast<bool>(out);
}

}  // namespace walkmate::bench
