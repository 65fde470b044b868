#pragma once
// Writes a scenario as scenario YAML v1 text (with the format's extensions), so that generated
// scenarios are read back by the same strict parser as hand-written ones.
#include <string>
#include <vector>

#include "walkmate/scenario/scenario.hpp"

namespace walkmate::bench {

/// The YAML text of s: keys in the contract's order, optional blocks only when set, numbers
/// with fixed decimals (3 for lengths and times, 4 for angles), so that the same scenario always
/// gives the same bytes. Paths are written as s.map, user.track.file and crowd.file hold them.
/// Each comment line becomes a "# " line above the document.
std::string scenario_yaml(const Scenario& s, const std::vector<std::string>& comment = {});

}  // namespace walkmate::bench
