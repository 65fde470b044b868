#pragma once
// The corridor benchmark runner (spec/scenarios.md "Command line"): runs scenario files through
// the simulator with one or more controllers, in parallel over files, and reports per row.
// One broken file never stops the others: its row carries the error.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "walkmate/bench/metrics.hpp"
#include "walkmate/control/controller.hpp"
#include "walkmate/core/sensor_layout.hpp"
#include "walkmate/map/occupancy_grid.hpp"
#include "walkmate/scenario/scenario.hpp"

namespace walkmate::bench {

/// What a controller is built from: the scenario (route, limits, user), the map the robot is
/// given (the building, without the scenario's obstacles) and the sensor layout.
struct ControllerSetup {
  const Scenario& scenario;
  const OccupancyGrid& prior_map;
  const SensorLayout& layout;
};
using ControllerFactory = std::function<std::unique_ptr<Controller>(const ControllerSetup&)>;

/// Names of the controllers the benchmark can run, in registration order.
std::vector<std::string> controller_names();
/// Builds a controller by name. Throws InputError (key "controller") for an unknown name.
std::unique_ptr<Controller> make_controller(const std::string& name, const ControllerSetup& setup);
/// The controller a scenario runs with when none is named: the most capable registered one for
/// its mode (non_assisted mode: "non_assisted").
std::string default_controller(const Scenario& s);

/// One row of results: one scenario run by one controller (or a file that could not run).
struct ScenarioResult {
  std::string file;
  std::string name;
  std::string controller;
  std::string mode, profile;
  std::string kind, map, contact;     ///< the scenario's kind (may be empty), map stem, contact
  std::optional<std::string> error;   ///< set when it could not run (then no metrics)
  std::optional<RunMetrics> metrics;
  std::vector<std::string> expect_failures;
  bool has_expect = false;
  std::uint64_t seed = 0;
  std::string picture;                ///< file name of the SVG, relative to the output folder
  double wall_s = 0.0;                ///< wall-clock time of the run
};

struct RunOptions {
  std::vector<std::string> controllers;  ///< empty: default_controller() per scenario
  int jobs = 1;                          ///< scenario files run in parallel
  std::string out_dir;                   ///< where pictures go (empty: none)
  /// Each scenario runs this many times, with seeds seed, seed + 1, ... (the file's seed first):
  /// a success rate over the simulator's random draws rather than one draw.
  int seeds = 1;
  bool pictures = true;
  /// Called (under a lock) after each file: done, total, the rows of that file.
  std::function<void(std::size_t, std::size_t, const std::vector<ScenarioResult>&)> on_file_done;
};

/// Runs every file with every controller. Rows come back in file order, then controller order.
std::vector<ScenarioResult> run_scenarios(const std::vector<std::string>& files, const RunOptions& options);

/// Runs one loaded scenario with one controller (no picture).
ScenarioResult run_one(const Scenario& s, const std::string& controller);

/// 2 when a row could not run, else 1 when a row missed its expect, else 0.
int exit_status(const std::vector<ScenarioResult>& rows);

/// results.json as the spec lists (plus extensions). Throws std::runtime_error on I/O failure.
void write_results_json(const std::string& path, const std::vector<ScenarioResult>& rows);
std::string results_json_text(const std::vector<ScenarioResult>& rows);

/// A fixed-width table of the rows, one line each, and a totals line.
std::string summary_table(const std::vector<ScenarioResult>& rows);

}  // namespace walkmate::bench
