#pragma once
// A scenario's crowd (extension, issue 9): the other pedestrians of a recorded ETH/UCY scene,
// selected by the scenario's crowd block and replayed on the scene's shared clock, so that they
// walk around the followed person as they did in the recording.
#include <vector>

#include "walkmate/scenario/pedestrian_tracks.hpp"
#include "walkmate/scenario/scenario.hpp"

namespace walkmate {

struct CrowdMember {
  long long id = 0;     ///< pedestrian id in the file
  ReplayedTrack track;  ///< scene time: 0 at crowd.start_frame
};

/// The crowd's members (empty without a crowd block), ordered by id. Applies exclude (and the
/// user's own id when the file is the user's), within_m, then max_people (nearest first).
/// Throws InputError naming the scenario file and the crowd key: the file cannot be read, an
/// excluded id is not in it, or nobody is left.
std::vector<CrowdMember> load_crowd(const Scenario& s);

}  // namespace walkmate
