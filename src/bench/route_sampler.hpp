#pragma once
// Routes through a building for generated scenarios: a start with room around it and 2-4 legs
// along the planner's grid search (kept to the middle of doorways), shortened to straight legs
// that keep the shell's clearance, 7-40 m in all.
#include <optional>
#include <vector>

#include "bench/generator_rng.hpp"
#include "bench/map_space.hpp"

namespace walkmate::bench {

struct RouteLimits {
  int min_legs = 2, max_legs = 4;
  double min_length = 7.0, max_length = 40.0;
};

struct SampledRoute {
  Vec2 start;
  std::vector<Vec2> points;  ///< the scenario's route (the start not included)
  std::vector<Vec2> polyline() const;
  double length() const;
  double start_heading() const;
};

/// A point at arc length s along a polyline, with the unit direction of its segment.
struct PolylinePoint {
  Vec2 position;
  Vec2 direction;
};
PolylinePoint point_along(const std::vector<Vec2>& polyline, double s);
double polyline_length(const std::vector<Vec2>& polyline);

/// A route as limits asks, or nothing after `attempts` tries.
std::optional<SampledRoute> sample_route(const MapSpace& space, GeneratorRng& rng, const RouteLimits& limits,
                                         int attempts = 40);

}  // namespace walkmate::bench
