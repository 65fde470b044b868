#pragma once
// One generated scenario of a given kind on one map: the route or recorded walk, the user, the
// unmapped obstacles, passers-by and faults, and the file's comment saying what it holds.
#include <optional>
#include <string>
#include <vector>

#include "bench/generator_rng.hpp"
#include "bench/map_space.hpp"
#include "bench/track_placer.hpp"
#include "walkmate/scenario/scenario.hpp"

namespace walkmate::bench {

struct WalkContext {
  MapSpace& space;
  const TrackLibrary* tracks;  ///< null: no recordings (follow_track cannot be built)
  std::string tracks_ref;      ///< the recordings' folder as the scenario file names it
};

struct BuiltWalk {
  Scenario scenario;  ///< everything but name, kind, map and file
  std::vector<std::string> comment;
};

/// A walk of `kind` (one of scenario_kinds()); ordinal counts the walks of that kind so far,
/// and cycles the profile, contact, role or variant so that every one of them comes up.
/// Nothing when this draw found no placement (the caller draws again).
std::optional<BuiltWalk> build_walk(const std::string& kind, WalkContext& context, GeneratorRng& rng,
                                    std::size_t ordinal);

}  // namespace walkmate::bench
