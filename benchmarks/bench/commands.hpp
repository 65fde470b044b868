#pragma once
// walkmate-bench subcommands. Each cmd_<name>.cpp defines add_<name>_command(), which adds the
// subcommand to the app and sets its callback; the callback stores the process exit code in
// *exit_code.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace walkmate::bench {

void add_validate_command(CLI::App& app, int* exit_code);
void add_run_command(CLI::App& app, int* exit_code);
/// The run command's work (also used for the default suite).
int run_suite(const std::vector<std::string>& paths, const std::string& out_dir, int jobs,
              const std::vector<std::string>& controllers, int seeds = 1, const std::string& shard = "");
void add_map_from_log_command(CLI::App& app, int* exit_code);
void add_merge_command(CLI::App& app, int* exit_code);
void add_generate_command(CLI::App& app, int* exit_code);

}  // namespace walkmate::bench
