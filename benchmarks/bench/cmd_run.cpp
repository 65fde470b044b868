// walkmate-bench run PATH... --out DIR [--jobs N] [--controller NAME...] [--seeds N] [--shard K/N]: runs
// scenarios through the simulator, writes DIR/results.json and a picture per scenario, prints a
// summary table. --shard runs one part of the (scenario x seed) list (merge joins the parts).
// Exit status (spec): 0 all ran and met their expect, 1 some missed it, 2 some could not run.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "walkmate/bench/html_report.hpp"
#include "walkmate/bench/runner.hpp"
#include "walkmate/scenario/scenario.hpp"
#ifdef WALKMATE_HAVE_ROSBAG
#include "walk_bag.hpp"
#endif

namespace walkmate::bench {

int run_suite(const std::vector<std::string>& paths, const std::string& out_dir, int jobs,
              const std::vector<std::string>& controllers, int seeds, const std::string& shard) {
  for (const std::string& c : controllers) {
    const auto names = controller_names();
    if (std::find(names.begin(), names.end(), c) == names.end()) {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      std::fprintf(stderr, "error: --controller %s: unknown (known: %s)\n", c.c_str(), list.c_str());
      return 2;
    }
  }
  RunOptions options;
  try {
    if (!shard.empty()) options.shard = parse_shard(shard);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  std::error_code out_error;
  std::filesystem::create_directories(out_dir, out_error);
  if (out_error) {  // before any run: none of them could be written
    std::fprintf(stderr, "error: --out %s: cannot create the folder: %s\n", out_dir.c_str(), out_error.message().c_str());
    return 2;
  }
  std::vector<std::string> missing;
  const std::vector<std::string> files = find_scenario_files(paths, &missing);
  options.controllers = controllers;
  options.jobs = jobs;
  options.out_dir = out_dir;
  options.seeds = seeds;
  auto progress = std::make_shared<ProgressPrinter>(stderr, isatty(fileno(stderr)) != 0);
  options.on_progress = [progress](const Progress& p) { progress->update(p); };
  std::vector<ScenarioResult> rows = run_scenarios(files, options);
  for (ScenarioResult& r : missing_file_rows(missing, files.size(), options)) rows.push_back(std::move(r));
  const std::string json_path = (std::filesystem::path(out_dir) / "results.json").string();
  try {
    std::filesystem::create_directories(out_dir);
    std::optional<ShardInfo> sharded;
    if (!shard.empty()) sharded = shard_info(files, missing, options);
    write_results_json(json_path, rows, sharded);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  std::printf("%s", summary_table(rows).c_str());
  if (files.empty() && missing.empty()) std::printf("warning: no *.yaml scenario files found\n");
  std::printf("results: %s\n", json_path.c_str());
  try {  // the report a person opens, from the rows just written (a failure costs no results)
    std::printf("report: %s\n", write_html_report(out_dir).c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: report: %s\n", e.what());
  }
  return exit_status(rows);
}

void add_run_command(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand("run", "run scenarios through the simulator and write results.json");
  auto paths = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  auto jobs = std::make_shared<int>(1);
  auto controllers = std::make_shared<std::vector<std::string>>();
  auto seeds = std::make_shared<int>(1);
  auto shard = std::make_shared<std::string>();
  cmd->add_option("PATH", *paths, "scenario files, or folders searched for *.yaml")->required();
  cmd->add_option("--out", *out, "output folder (results.json, pictures)")->required();
  cmd->add_option("--jobs,-j", *jobs, "scenario files run in parallel")->check(CLI::Range(1, 256));
  cmd->add_option("--controller", *controllers, "controllers to run each scenario with (default: per mode)");
  cmd->add_option("--seeds", *seeds, "runs per scenario, with seeds seed, seed + 1, ... (default 1)")->check(CLI::Range(1, 1000));
  cmd->add_option("--shard", *shard, "run only part K of N of the (scenario x seed) list, e.g. 2/8 (join the parts with merge)");
  auto bag = std::make_shared<std::string>();
  cmd->add_option("--bag", *bag, "write the first scenario's walk as a rosbag with Pepper's topics (needs ROS 1)");
  cmd->callback([=] {
    if (!bag->empty()) {
#ifdef WALKMATE_HAVE_ROSBAG
      *exit_code = write_walk_bag(paths->front(), controllers->empty() ? "" : controllers->front(), *bag);
#else
      std::fprintf(stderr, "error: --bag %s: walkmate-bench was built without ROS 1 (scripts/install-deps.sh)\n", bag->c_str());
      *exit_code = 2;
#endif
      return;
    }
    *exit_code = run_suite(*paths, *out, *jobs, *controllers, *seeds, *shard);
  });
}

}  // namespace walkmate::bench
