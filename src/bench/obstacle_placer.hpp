#pragma once
// Unmapped furniture for generated scenarios: boxes, cylinders and chairs on or beside a route,
// each kept only when the planner's grid search, with the obstacles inflated by the shell's
// clearance, still finds a way from the start through every route point (a detour of at most
// half the route again). A deliberately blocked variant reports when there is no such way.
#include <optional>
#include <string>
#include <vector>

#include "bench/generator_rng.hpp"
#include "bench/map_space.hpp"
#include "bench/route_sampler.hpp"
#include "walkmate/scenario/scenario.hpp"

namespace walkmate::bench {

struct PlacedObstacles {
  std::vector<ObstacleSpec> obstacles;
  std::vector<std::string> notes;  ///< one line per obstacle, for the file's comment
  bool blocked = false;            ///< no way round: the robot must stop safely
};

/// How the inflated obstacles leave the route passable.
enum class WayRound { clear, detour_too_long, none };

/// The grid search through start and every route point with `obstacles` in the world.
WayRound check_way_round(MapSpace& space, const SampledRoute& route, const std::vector<ObstacleSpec>& obstacles);

/// 1-3 obstacles that leave a way round; with block, one obstacle across the route where it is
/// narrow, kept only when it leaves no way round (none, or only a longer detour; then blocked is
/// set). Nothing when no placement
/// works.
std::optional<PlacedObstacles> place_obstacles(MapSpace& space, GeneratorRng& rng, const SampledRoute& route,
                                               int count, bool block);

}  // namespace walkmate::bench
