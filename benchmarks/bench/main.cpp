// walkmate-bench: the corridor benchmark CLI (see spec/scenarios.md and the README).
#include <cstdio>
#include <exception>

#include "commands.hpp"

namespace {
int run_cli(int argc, const char* const* argv) {
  CLI::App app{"walkmate-bench " WALKMATE_VERSION ": corridor benchmark for shared-control walking"};
  app.require_subcommand(0, 1);
  int exit_code = 0;
  walkmate::bench::add_validate_command(app, &exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (app.get_subcommands().empty()) {
    // No subcommand: validate the default suite (until `run` exists, see README).
    const char* args[] = {argv[0], "validate", WALKMATE_DEFAULT_SUITE};
    return run_cli(3, args);
  }
  return exit_code;
}
}  // namespace

int main(int argc, char** argv) { return run_cli(argc, argv); }
