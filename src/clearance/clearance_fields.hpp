#pragma once
// The fields of the footprint and of the live clearance window (see core/config_schema.hpp).
#include <string>

#include "core/config_schema.hpp"
#include "walkmate/clearance/footprint.hpp"
#include "walkmate/clearance/local_clearance_map.hpp"

namespace walkmate {

template <class V>
void fields(V& v, FootprintConfig& c) {
  using schema::above;
  using schema::in;
  v.points("vertices", c.vertices, "m",
           "The base's shell in the base frame: a convex polygon, counter-clockwise, the base origin "
           "strictly inside (default: Pepper's shell, 11 vertices, circumscribed radius 0.257 m).");
  const std::size_t n = c.vertices.size();
  v.rule(n >= 3 && n <= static_cast<std::size_t>(kMaxFootprintVertices), "vertices.size", static_cast<double>(n),
         "must be in [3, " + std::to_string(kMaxFootprintVertices) + "]");
  for (std::size_t i = 0; i < n && n >= 3; ++i) {
    const Vec2 a = c.vertices[i], b = c.vertices[(i + 1) % n], d = c.vertices[(i + 2) % n];
    const std::string at = "vertices[" + std::to_string(i) + "]";
    v.rule(norm(b - a) >= 1e-4, at, norm(b - a), "repeated vertex");
    v.rule(cross(b - a, d - b) > 0.0, "vertices[" + std::to_string((i + 1) % n) + "]", cross(b - a, d - b),
           "the polygon must be strictly convex and counter-clockwise");
    // The base origin must be strictly inside (the field-based culling measures from it).
    v.rule(cross(b - a, Vec2{} - a) > 0.0, at, a.x, "the base origin must lie strictly inside the polygon");
  }
  v.number("z_min_m", c.z_min_m, in(0.0, 5.0), "m", "Lowest point of the shell above the floor (ground clearance).");
  v.number("z_max_m", c.z_max_m, above(0.0, 5.0), "m", "Highest point of the shell the clearance considers.");
  v.rule(c.z_max_m > c.z_min_m, "z_max_m", c.z_max_m, "must be > z_min_m");
  v.number("inflation_m", c.inflation_m, in(0.0, 0.3), "m",
           "Safety margin added all around the polygon (mitred offset, never smaller than asked).");
}

inline constexpr schema::Option<ClearanceSolver> kClearanceSolverNames[] = {
    {"fcl", ClearanceSolver::fcl}, {"fcl_epa", ClearanceSolver::fcl_epa}, {"analytic", ClearanceSolver::analytic}};

inline constexpr schema::Option<WorldModel> kWorldModelNames[] = {{"hits", WorldModel::hits},
                                                                   {"octomap", WorldModel::octomap}};

template <class V>
void fields(V& v, LocalClearanceConfig& c) {
  using schema::above;
  using schema::in;
  v.number("size_m", c.size_m, in(1.0, 40.0), "m", "Side of the live window, centred on the robot.");
  v.number("resolution_m", c.resolution_m, in(0.01, 0.5), "m", "Cell size of the live window.");
  v.rule(c.size_m / c.resolution_m <= 1000.0, "size_m", c.size_m, "must be at most 1000 cells");
  v.number("hit_lifetime_s", c.hit_lifetime_s, above(0.0, 600.0), "s", "How long a live hit counts.");
  v.number("unseen_hit_lifetime_s", c.unseen_hit_lifetime_s, above(0.0, 600.0), "s",
           "How long a laser hit counts where no laser looks now (the rear wedge, the gaps between the lasers): "
           "not seeing it again there is no evidence that it left.");
  v.number("unseen_min_seen_s", c.unseen_min_seen_s, in(0.0, 600.0), "s",
           "Only a hit the lasers saw in place this long is remembered where no laser looks: what stood still, "
           "not a passer-by's legs.");
  v.rule(c.unseen_hit_lifetime_s >= c.hit_lifetime_s, "unseen_hit_lifetime_s", c.unseen_hit_lifetime_s,
         "must be >= hit_lifetime_s");
  v.flag("clear_along_beams", c.clear_along_beams,
         "hits: laser beams erase the live hits they pass through (octomap: beams always carve free space).");
  v.flag("use_sonars", c.use_sonars, "Sonar echoes mark their arc (60 deg cone) at the range.");
  v.flag("use_bumpers", c.use_bumpers, "A pressed bumper marks a hit just outside the shell at the bumper.");
  v.flag("use_infrared", c.use_infrared,
         "octomap only: the infrared spots go into the OctoMap (a firing spot marks its whole axis, a silent one "
         "carves it free). Off by default: a firing spot does not say where on its axis the obstacle is, so the "
         "window would hold one at the shell beside everything the base passes within the spot's range.");
  v.flag("unknown_is_obstacle", c.unknown_is_obstacle, "Unknown prior cells (and outside the prior) block.");
  v.number("field_max_distance_m", c.field_max_distance_m, above(0.0, 40.0), "m", "Distance field saturation.");
  v.number("query_range_m", c.query_range_m, above(0.0, 20.0), "m",
           "Exact clearance up to this distance (beyond: a lower bound).");
  v.choice("clearance_solver", c.clearance_solver, kClearanceSolverNames,
           "The narrow phase over the cells the distance field picks. fcl: FCL's GJK (libccd), the shell prism "
           "against each cell's column, a contact's depth from the closed form (default, allocation-free); fcl_epa: "
           "FCL's EPA for that depth too (allocates in contact); analytic: the closed-form polygon to square distance.");
  v.rule(c.query_range_m + 0.3 + c.resolution_m <= 0.5 * c.size_m, "query_range_m", c.query_range_m,
         "must be <= size_m / 2 - 0.3 m - 1 cell");
  v.rule(c.field_max_distance_m > c.query_range_m && c.field_max_distance_m <= c.size_m, "field_max_distance_m",
         c.field_max_distance_m, "must be > query_range_m and <= size_m");
  v.number("unmapped_prior_gap_m", c.unmapped_prior_gap_m, in(0.0, 1.0), "m",
           "Laser hits closer than this (per axis) to a prior obstacle count as that obstacle, not as an "
           "unmapped one (localisation error, walls drawn thinner than they are).");
  v.number("unmapped_recent_s", c.unmapped_recent_s, above(0.0, 600.0), "s",
           "An unmapped hit stops the base only while it is this recent, so the stop lifts as soon as the "
           "way is clear.");
  v.rule(c.unmapped_recent_s <= c.hit_lifetime_s, "unmapped_recent_s", c.unmapped_recent_s,
         "must be <= hit_lifetime_s");
  v.choice("world_model", c.world_model, kWorldModelNames,
           "Where the window's live hits come from. hits: the window's own ring of raw hits, a beam erases what it "
           "passes through (default); octomap: an OctoMap of every laser, sonar, infrared and bumper reading "
           "(ray-cast clearing, log-odds per sensor, the footprint's height band), the window following the "
           "columns OctoMap's change detection reports.");
  const auto probability = in(0.01, 0.99);
  v.number("octomap_laser_hit", c.octomap_laser_hit, probability, "", "octomap: P(occupied) where a laser beam ends.");
  v.number("octomap_laser_miss", c.octomap_laser_miss, probability, "", "octomap: P(occupied) where a laser beam passes.");
  v.number("octomap_sonar_hit", c.octomap_sonar_hit, probability, "", "octomap: P(occupied) on a sonar echo's arc.");
  v.number("octomap_sonar_miss", c.octomap_sonar_miss, probability, "", "octomap: P(occupied) inside a sonar's cone short of the echo.");
  v.number("octomap_infrared_hit", c.octomap_infrared_hit, probability, "", "octomap: P(occupied) along a firing infrared spot's axis.");
  v.number("octomap_clamp_min", c.octomap_clamp_min, probability, "", "octomap: the lowest P(occupied) a cell keeps.");
  v.number("octomap_clamp_max", c.octomap_clamp_max, probability, "", "octomap: the highest P(occupied) a cell keeps.");
  v.rule(c.octomap_clamp_min < 0.5 && c.octomap_clamp_max > 0.5, "octomap_clamp_max", c.octomap_clamp_max,
         "the clamps must straddle 0.5 (min < 0.5 < max)");
  v.rule(c.octomap_laser_hit > 0.5 && c.octomap_sonar_hit > 0.5 && c.octomap_infrared_hit > 0.5, "octomap_laser_hit",
         c.octomap_laser_hit, "hits must be > 0.5");
  v.rule(c.octomap_laser_miss < 0.5 && c.octomap_sonar_miss < 0.5, "octomap_laser_miss", c.octomap_laser_miss,
         "misses must be < 0.5");
}

}  // namespace walkmate
