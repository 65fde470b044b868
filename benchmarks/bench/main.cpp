// walkmate-bench: the corridor benchmark CLI (see docs/scenarios.md and the README).
#include <cstdio>
#include <algorithm>
#include <exception>
#include <thread>

#include "commands.hpp"

namespace {
int run_cli(int argc, const char* const* argv) {
  CLI::App app{"walkmate-bench " WALKMATE_VERSION ": corridor benchmark for shared-control walking"};
  app.require_subcommand(0, 1);
  app.set_version_flag("--version", "walkmate-bench " WALKMATE_VERSION, "print the version and exit");
  int exit_code = 0;
  walkmate::bench::add_validate_command(app, &exit_code);
  walkmate::bench::add_run_command(app, &exit_code);
  walkmate::bench::add_map_from_log_command(app, &exit_code);
  walkmate::bench::add_merge_command(app, &exit_code);
  walkmate::bench::add_generate_command(app, &exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (app.get_subcommands().empty()) {
    // No subcommand: run the default suite shipped in maps/scenarios with a summary table,
    // on every core, results in ./walkmate-bench-results.
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    return walkmate::bench::run_suite({WALKMATE_DEFAULT_SUITE}, "walkmate-bench-results", static_cast<int>(cores), {});
  }
  return exit_code;
}
}  // namespace

int main(int argc, char** argv) { return run_cli(argc, argv); }
