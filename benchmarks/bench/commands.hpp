#pragma once
// walkmate-bench subcommands. Each cmd_<name>.cpp defines add_<name>_command(), which adds the
// subcommand to the app and sets its callback; the callback stores the process exit code in
// *exit_code.
#include <CLI/CLI.hpp>

namespace walkmate::bench {

void add_validate_command(CLI::App& app, int* exit_code);

}  // namespace walkmate::bench
