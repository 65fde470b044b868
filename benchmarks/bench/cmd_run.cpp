// walkmate-bench run PATH... --out DIR [--jobs N] [--controller NAME...] [--seeds N]: runs scenarios through
// the simulator, writes DIR/results.json and a picture per scenario, prints a summary table.
// Exit status (spec): 0 all ran and met their expect, 1 some missed it, 2 some could not run.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "commands.hpp"
#include "walkmate/bench/runner.hpp"
#include "walkmate/scenario/scenario.hpp"
#ifdef WALKMATE_HAVE_ROSBAG
#include "walk_bag.hpp"
#endif

namespace walkmate::bench {

int run_suite(const std::vector<std::string>& paths, const std::string& out_dir, int jobs,
              const std::vector<std::string>& controllers, int seeds) {
  for (const std::string& c : controllers) {
    const auto names = controller_names();
    if (std::find(names.begin(), names.end(), c) == names.end()) {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      std::fprintf(stderr, "error: --controller %s: unknown (known: %s)\n", c.c_str(), list.c_str());
      return 2;
    }
  }
  std::vector<std::string> missing;
  const std::vector<std::string> files = find_scenario_files(paths, &missing);
  RunOptions options;
  options.controllers = controllers;
  options.jobs = jobs;
  options.out_dir = out_dir;
  options.seeds = seeds;
  const bool tty = isatty(fileno(stderr)) != 0;
  options.on_file_done = [tty](std::size_t done, std::size_t total, const std::vector<ScenarioResult>& rows) {
    if (!tty) return;
    const std::string name = rows.empty() ? "" : rows.front().name;
    std::fprintf(stderr, "\r[%zu/%zu] %-50.50s", done, total, name.c_str());
    if (done == total) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  };
  std::vector<ScenarioResult> rows = run_scenarios(files, options);
  for (const std::string& m : missing) {
    ScenarioResult r;
    r.file = m;
    r.name = std::filesystem::path(m).stem().string();
    r.error = m + ": no such file or folder";
    rows.push_back(r);
  }
  std::filesystem::create_directories(out_dir);
  const std::string json_path = (std::filesystem::path(out_dir) / "results.json").string();
  try {
    write_results_json(json_path, rows);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  std::printf("%s", summary_table(rows).c_str());
  if (files.empty() && missing.empty()) std::printf("warning: no *.yaml scenario files found\n");
  std::printf("results: %s\n", json_path.c_str());
  return exit_status(rows);
}

void add_run_command(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand("run", "run scenarios through the simulator and write results.json");
  auto paths = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  auto jobs = std::make_shared<int>(1);
  auto controllers = std::make_shared<std::vector<std::string>>();
  auto seeds = std::make_shared<int>(1);
  cmd->add_option("PATH", *paths, "scenario files, or folders searched for *.yaml")->required();
  cmd->add_option("--out", *out, "output folder (results.json, pictures)")->required();
  cmd->add_option("--jobs,-j", *jobs, "scenario files run in parallel")->check(CLI::Range(1, 256));
  cmd->add_option("--controller", *controllers, "controllers to run each scenario with (default: per mode)");
  cmd->add_option("--seeds", *seeds, "runs per scenario, with seeds seed, seed + 1, ... (default 1)")->check(CLI::Range(1, 1000));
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
    *exit_code = run_suite(*paths, *out, *jobs, *controllers, *seeds);
  });
}

}  // namespace walkmate::bench
