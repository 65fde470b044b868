// walkmate-bench generate MAP.yaml... --count N --seed S --out DIR [--mix KIND=W,...] [--twins]
// [--tracks DIR]: writes N generated scenarios per map into DIR (see
// include/walkmate/bench/scenario_generator.hpp for the kinds). A map that cannot be used is
// reported and the other maps are still generated. Exit status: 0 all maps done, 2 otherwise.
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "walkmate/bench/scenario_generator.hpp"

namespace walkmate::bench {

namespace {

struct GenerateArgs {
  std::vector<std::string> maps;
  int count = 200;
  std::uint64_t seed = 1;
  std::string out;
  std::string mix;
  bool twins = false;
  // The recordings shipped next to the default suite (maps/pedestrians).
  std::string tracks = (std::filesystem::path(WALKMATE_DEFAULT_SUITE).parent_path() / "pedestrians").string();
};

int generate(const GenerateArgs& a) {
  GeneratorOptions options;
  options.count = a.count;
  options.seed = a.seed;
  options.twins = a.twins;
  options.tracks_dir = a.tracks;
  try {
    if (!a.mix.empty()) options.mix = parse_mix(a.mix);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  int failed = 0;
  std::size_t written = 0;
  for (const std::string& map : a.maps) {
    try {
      const std::vector<GeneratedScenario> scenarios = generate_scenarios(map, a.out, options);
      write_generated(scenarios);
      std::map<std::string, int> by_kind;
      std::size_t twins = 0;
      for (const GeneratedScenario& g : scenarios) {
        if (g.twin) {
          ++twins;
        } else {
          ++by_kind[g.kind];
        }
      }
      std::string kinds;
      for (const auto& [kind, n] : by_kind) kinds += (kinds.empty() ? "" : ", ") + kind + " " + std::to_string(n);
      std::printf("%s: %zu scenario(s) (%s), %zu non_assisted twin(s)\n", map.c_str(), scenarios.size() - twins,
                  kinds.c_str(), twins);
      written += scenarios.size();
    } catch (const std::exception& e) {
      std::printf("ERROR %s\n", e.what());
      ++failed;
    }
  }
  std::printf("%zu scenario file(s) written to %s, %d map(s) with errors\n", written, a.out.c_str(), failed);
  return failed > 0 ? 2 : 0;
}

}  // namespace

void add_generate_command(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand("generate", "write generated scenarios for building maps (map_server YAML)");
  auto args = std::make_shared<GenerateArgs>();
  cmd->add_option("MAP", args->maps, "map_server maps (.yaml)")->required();
  cmd->add_option("--count", args->count, "scenarios per map (default 200)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--seed", args->seed, "the same seed gives the same files (default 1)");
  cmd->add_option("--out", args->out, "output folder")->required();
  cmd->add_option("--mix", args->mix,
                  "KIND=W,... weights of pushed_clear pushed_obstacles pushed_people follow_route follow_track faults");
  cmd->add_flag("--twins", args->twins, "add a non_assisted twin of each pushed walk");
  cmd->add_option("--tracks", args->tracks, "folder of ETH/UCY recordings for follow_track (default: maps/pedestrians)");
  cmd->callback([args, exit_code] { *exit_code = generate(*args); });
}

}  // namespace walkmate::bench
