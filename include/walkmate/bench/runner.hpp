#pragma once
// The corridor benchmark runner (docs/scenarios.md "Command line"): runs scenario files through
// the simulator with one or more controllers, in parallel over files, and reports per row.
// One broken file never stops the others: its row carries the error.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "walkmate/bench/metrics.hpp"
#include "walkmate/bench/progress.hpp"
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
  /// Position of this row's (scenario x seed) pair in the run's list (see Shard): rows sort by
  /// it, so the shards of a campaign merge back into the order of a single run.
  std::size_t run_index = 0;
};

/// Part `index` (1-based) of `count` disjoint parts of a run's (scenario x seed) list. Pair u
/// (file-major, seed-minor: u = file * seeds + seed offset) belongs to part u % count + 1, so
/// the assignment depends only on the list and every part gets an even share of each file.
struct Shard {
  int index = 1;
  int count = 1;
};
/// "K/N" with 1 <= K <= N. Throws InputError (key "--shard") otherwise.
Shard parse_shard(const std::string& text);
/// Whether pair u of the list belongs to the shard.
bool in_shard(std::size_t u, const Shard& shard);


struct RunOptions {
  std::vector<std::string> controllers;  ///< empty: default_controller() per scenario
  int jobs = 1;                          ///< scenario files run in parallel
  std::string out_dir;                   ///< where pictures go (empty: none)
  /// Each scenario runs this many times, with seeds seed, seed + 1, ... (the file's seed first):
  /// a success rate over the simulator's random draws rather than one draw.
  int seeds = 1;
  bool pictures = true;
  Shard shard;  ///< only this shard's (scenario x seed) pairs run
  /// Called (under a lock) after each run, and once at the start (done = 0).
  std::function<void(const Progress&)> on_progress;
};

/// Runs every file with every controller. Rows come back in file order, then seed order, then
/// controller order; a file that cannot be loaded gives one error row (in the shard that owns
/// its first seed). No exception escapes: whatever one scenario throws becomes its row's error.
std::vector<ScenarioResult> run_scenarios(const std::vector<std::string>& files, const RunOptions& options);
/// The error rows of paths that do not exist, numbered after the files' pairs (as a run that
/// appends them to run_scenarios' rows lists them), those of options.shard only.
std::vector<ScenarioResult> missing_file_rows(const std::vector<std::string>& missing, std::size_t files,
                                              const RunOptions& options);

/// Runs one loaded scenario with one controller (no picture).
ScenarioResult run_one(const Scenario& s, const std::string& controller);

/// 2 when a row could not run, else 1 when a row missed its expect, else 0.
int exit_status(const std::vector<ScenarioResult>& rows);

/// The identity of a sharded run, written into each shard's results.json ("shard") so that
/// merge can check that its inputs are the parts of one campaign.
struct ShardInfo {
  Shard shard;
  std::size_t pairs = 0;  ///< (scenario x seed) pairs of the whole list, missing paths included
  std::string key;        ///< a digest of the file list, seeds and controllers
};
/// The ShardInfo of a run over files and missing paths with options.
ShardInfo shard_info(const std::vector<std::string>& files, const std::vector<std::string>& missing,
                     const RunOptions& options);

/// results.json as the spec lists (plus extensions), always valid UTF-8 (bytes that are not are
/// written as the text `\xNN`) and with a "shard" object when shard is given. Written atomically
/// (a crash leaves the old file or the new one); throws InputError on I/O failure.
void write_results_json(const std::string& path, const std::vector<ScenarioResult>& rows,
                        const std::optional<ShardInfo>& shard = std::nullopt);
std::string results_json_text(const std::vector<ScenarioResult>& rows,
                              const std::optional<ShardInfo>& shard = std::nullopt);
/// text with every byte that is not part of a valid UTF-8 sequence replaced by "\xNN".
std::string valid_utf8(const std::string& text);

/// Joins the results.json of a campaign's shards (one folder each) into out_dir/results.json,
/// rows in the order of a single run, the summary recomputed, and copies the shards' other
/// files (pictures, session summaries) into out_dir. Throws InputError naming the folder for a
/// missing, repeated or foreign shard, a version mismatch or an unreadable results.json.
/// Returns the merged rows' exit status (as exit_status()).
int merge_results(const std::vector<std::string>& shard_dirs, const std::string& out_dir);

/// A fixed-width table of the rows, one line each, and a totals line.
std::string summary_table(const std::vector<ScenarioResult>& rows);

}  // namespace walkmate::bench
