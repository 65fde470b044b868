#include "bench/session_truth.hpp"

#include <cmath>

#include "walkmate/safety/safety_config.hpp"

namespace walkmate::bench {

session::SessionTruth session_truth(const sim::Simulation& simulation, const sim::RunLog& log, const RunMetrics& m) {
  session::SessionTruth t;
  t.min_clearance_m = m.min_clearance_m;
  const sim::World& w = simulation.world();
  for (const auto& box : w.boxes()) t.obstacles.push_back(box);
  for (const auto& c : w.cylinders()) {
    std::vector<Vec2> ring;
    for (int k = 0; k < 24; ++k) {
      const double a = k * (2.0 * 3.141592653589793 / 24.0);
      ring.push_back(c.centre + Vec2{std::cos(a), std::sin(a)} * c.radius);
    }
    t.obstacles.push_back(std::move(ring));
  }
  for (const auto& mv : w.moving()) {
    std::vector<Vec2> path;
    for (const TimedWaypoint& p : mv.waypoints) path.push_back({p.x, p.y});
    if (path.size() >= 2) t.people_paths.push_back(std::move(path));
  }
  if (simulation.scenario().mode == ControlMode::follow) {
    std::vector<Vec2> person;
    for (std::size_t i = 0; i < log.steps.size(); i += 10) person.push_back(log.steps[i].person);
    if (person.size() >= 2) t.people_paths.push_back(std::move(person));
  }
  return t;
}

session::SessionInfo session_info(const Scenario& s) {
  session::SessionInfo info;
  info.patient_id = "simulated walker (" + s.name + ", seed " + std::to_string(s.seed) + ")";
  info.profile_id = to_string(s.user.profile);
  info.mode = s.mode;
  info.knee_temperature_limit_c = SafetyConfig{}.thermal.stop_c;  // the controllers' default guard
  return info;
}

}  // namespace walkmate::bench
