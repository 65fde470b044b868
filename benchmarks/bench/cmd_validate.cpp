// walkmate-bench validate PATH...: checks scenario files (and the maps and tracks they name).
// Exit status as for `run`: 0 all valid, 2 when any file cannot be run.
#include <cstdio>
#include <string>
#include <vector>

#include "commands.hpp"
#include "walkmate/scenario/scenario.hpp"

namespace walkmate::bench {

void add_validate_command(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand("validate", "check scenario files and the files they reference");
  auto paths = std::make_shared<std::vector<std::string>>();
  cmd->add_option("PATH", *paths, "scenario files, or folders searched for *.yaml")->required();
  cmd->callback([paths, exit_code] {
    std::vector<std::string> missing;
    const std::vector<std::string> files = find_scenario_files(*paths, &missing);
    int bad = 0;
    for (const std::string& m : missing) {
      std::printf("ERROR %s: no such file or folder\n", m.c_str());
      ++bad;
    }
    for (const std::string& f : files) {
      const std::vector<std::string> problems = validate_scenario(f);
      if (problems.empty()) {
        std::printf("ok    %s\n", f.c_str());
      } else {
        ++bad;
        for (const std::string& p : problems) std::printf("ERROR %s\n", p.c_str());
      }
    }
    std::printf("%zu scenario file(s) checked, %d with errors\n", files.size(), bad);
    if (files.empty() && missing.empty()) std::printf("warning: no *.yaml scenario files found\n");
    *exit_code = bad > 0 ? 2 : 0;
  });
}

}  // namespace walkmate::bench
