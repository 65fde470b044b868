// walkmate-bench merge DIR... --out DIR: joins the results.json of a campaign's shards (each
// the --out of `run --shard K/N`) into one, row for row what a single run writes, and copies
// their pictures and session summaries beside it.
// Exit status: the merged run's (0, 1 or 2, as run's), 2 when the shards cannot be merged.
#include <cstdio>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "walkmate/bench/runner.hpp"

namespace walkmate::bench {

void add_merge_command(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand("merge", "join the results.json of run --shard K/N parts into one");
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  cmd->add_option("DIR", *dirs, "the shards' output folders (each with a results.json)")->required();
  cmd->add_option("--out", *out, "output folder of the merged results.json and pictures")->required();
  cmd->callback([=] {
    try {
      *exit_code = merge_results(*dirs, *out);
      std::printf("merged %zu shard(s): %s/results.json\n", dirs->size(), out->c_str());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "error: %s\n", e.what());
      *exit_code = 2;
    }
  });
}

}  // namespace walkmate::bench
