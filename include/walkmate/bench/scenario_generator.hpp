#pragma once
// Generated benchmark scenarios (issue 19): N deterministic walks per building map, as scenario
// YAML v1 files, covering the modes, profiles, contacts, unmapped obstacles, passers-by, faults
// and recorded walks the benchmark contract knows. The same seed gives the same bytes.
#include <cstdint>
#include <string>
#include <vector>

namespace walkmate::bench {

/// The kinds of generated scenario (each file's `kind:`):
///   pushed_clear      an assisted walk along a route, nothing unmapped
///   pushed_obstacles  the same with 1-3 unmapped boxes, cylinders or chairs on or beside the
///                     route, each leaving a way round (1 in 8: a box across the way that leaves
///                     none within 1.5 x the route: the robot must stop without a collision)
///   pushed_people     the same with 1-3 passers-by: oncoming, crossing, standing in the way
///   follow_route      follow mode, a crutch user along a route (also out and back, and with a
///                     pedestrian passing close by)
///   follow_track      follow mode, a recorded ETH/UCY walk placed into the map, with its crowd
///                     (also walks that stop, turn back, or have a passer-by come close)
///   faults            a pushed or follow walk with 1-2 sensor faults at random times
const std::vector<std::string>& scenario_kinds();

struct KindWeight {
  std::string kind;
  double weight = 1.0;
};

/// pushed_clear 2, pushed_obstacles 3, pushed_people 2, follow_route 1, follow_track 1.5, faults 1.
std::vector<KindWeight> default_mix();
/// "KIND=W,KIND=W,...": only the kinds named, with those weights (>= 0, not all 0). Throws
/// InputError (key "--mix") naming the bad entry.
std::vector<KindWeight> parse_mix(const std::string& text);

struct GeneratorOptions {
  int count = 200;                        ///< scenarios per map (twins come on top)
  std::uint64_t seed = 1;
  std::vector<KindWeight> mix = default_mix();
  bool twins = false;                     ///< a non_assisted twin of each pushed (assisted) walk
  std::string tracks_dir;                 ///< ETH/UCY recordings (*.txt) for follow_track
};

struct GeneratedScenario {
  std::string file;  ///< `out_dir/<map stem>_<NNNN>_<kind>[_non_assisted].yaml`
  std::string kind;
  bool twin = false;  ///< the non_assisted twin of the scenario before it
  std::string yaml;
};

/// The scenarios of one map_server map, their paths (map, recordings) relative to out_dir. Each
/// is read back by the scenario parser before it is returned. Throws InputError for a map that
/// cannot be read or holds no walk of 7-40 m, a bad mix, or follow_track without recordings.
std::vector<GeneratedScenario> generate_scenarios(const std::string& map_yaml, const std::string& out_dir,
                                                  const GeneratorOptions& options);

/// Writes each file (creating its folder). Throws std::runtime_error on I/O failure.
void write_generated(const std::vector<GeneratedScenario>& scenarios);

}  // namespace walkmate::bench
