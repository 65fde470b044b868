#pragma once
// The simulator's truth for a run's session summary: what the robot could not know (where the
// obstacles not in its map really were, where people walked, the true closest approach).
#include "walkmate/bench/metrics.hpp"
#include "walkmate/session/session_recorder.hpp"
#include "walkmate/sim/simulation.hpp"

namespace walkmate::bench {

session::SessionTruth session_truth(const sim::Simulation& simulation, const sim::RunLog& log, const RunMetrics& m);

/// Who walked and how, as far as a simulated run knows it (the patient is the simulated person).
session::SessionInfo session_info(const Scenario& s);

}  // namespace walkmate::bench
