#pragma once
// Passers-by for generated scenarios, as the format's moving obstacles (discs on timed
// waypoints, seen by the sensors, never giving way): one walking the route toward the robot,
// one crossing it, one who steps into the way, stands there for a while and leaves. Their walks
// keep clear of the map's walls; their times follow the user's pace, so that they meet the robot.
#include <optional>
#include <string>

#include "bench/generator_rng.hpp"
#include "bench/map_space.hpp"
#include "bench/route_sampler.hpp"
#include "walkmate/scenario/scenario.hpp"

namespace walkmate::bench {

enum class PersonRole { oncoming, crossing, standing };
const char* to_string(PersonRole r) noexcept;

struct PlacedPerson {
  ObstacleSpec obstacle;
  std::string note;  ///< for the file's comment
};

/// A pedestrian in `role` near the route; user_speed (m/s) times the meeting. An oncoming walker
/// walks a stretch of the route at least 2 m wide (room to pass each other), 0.6-1.0 m to one
/// side of its line (less where a corner leaves less room), and then stands aside; `close` puts
/// them 0.45-0.7 m off the line (passing close by). Nothing when the map
/// leaves no room for that role here.
std::optional<PlacedPerson> place_person(const MapSpace& space, GeneratorRng& rng, const SampledRoute& route,
                                         PersonRole role, double user_speed, bool close = false);

}  // namespace walkmate::bench
