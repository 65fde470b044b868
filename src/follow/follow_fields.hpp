#pragma once
// The fields of follow mode's configuration (see core/config_schema.hpp).
#include <cmath>

#include "core/config_schema.hpp"
#include "walkmate/follow/follower.hpp"

namespace walkmate {

template <class V>
void fields(V& v, LegDetectorConfig& c) {
  using schema::in;
  v.number("jump_distance_m", c.jump_distance_m, in(0.02, 1.0), "m",
           "Consecutive points further apart than this start a new segment.");
  v.number("leg_width_min_m", c.leg_width_min_m, in(0.0, 0.5), "m", "A leg's width across the line of sight ...");
  v.number("leg_width_max_m", c.leg_width_max_m, in(0.0, 0.5), "m", "... at most this.");
  v.rule(c.leg_width_max_m >= c.leg_width_min_m, "leg_width_max_m", c.leg_width_max_m, "must be >= leg_width_min_m");
  v.number("body_width_min_m", c.body_width_min_m, in(0.0, 1.0), "m",
           "A blob of body width (legs together, a skirt, a body) ...");
  v.rule(c.body_width_min_m >= c.leg_width_min_m, "body_width_min_m", c.body_width_min_m, "must be >= leg_width_min_m");
  v.number("body_width_max_m", c.body_width_max_m, in(0.0, 1.5), "m", "... at most this.");
  v.rule(c.body_width_max_m >= c.body_width_min_m, "body_width_max_m", c.body_width_max_m, "must be >= body_width_min_m");
  v.number("pair_distance_max_m", c.pair_distance_max_m, in(0.0, 1.0), "m", "Two legs closer than this are one person.");
  v.number("background_margin_m", c.background_margin_m, in(0.0, 2.0), "m",
           "A leg stands free in front of its background by at least this on both sides.");
  v.number("min_range_m", c.min_range_m, in(0.0, 5.0), "m", "Ranges below this are ignored (the robot's own shell).");
  v.number("max_range_m", c.max_range_m, in(0.0, 50.0), "m", "Candidates further than this are ignored.");
  v.rule(c.max_range_m > c.min_range_m, "max_range_m", c.max_range_m, "must be > min_range_m");
  v.integer("max_segment_points", c.max_segment_points, 1, kMaxDetectorBeams,
            "Segments with more points than this are walls or furniture.");
  v.number("hint_radius_m", c.hint_radius_m, in(0.0, 2.0), "m",
           "A leg this close to a tracked person pairs only with another leg near that person.");
}

template <class V>
void fields(V& v, PersonTrackerConfig& c) {
  using schema::in;
  v.number("accel_std_mps2", c.accel_std_mps2, in(0.01, 20.0), "m/s^2",
           "White-acceleration noise of the constant-velocity model: how briskly people change pace.");
  v.number("steady_accel_std_mps2", c.steady_accel_std_mps2, in(0.01, 20.0), "m/s^2",
           "The same for the followed person's track, who walks slowly and changes pace gently.");
  v.number("leg_pair_std_m", c.leg_pair_std_m, in(0.005, 2.0), "m", "Measurement noise of a leg pair (per axis).");
  v.number("single_leg_std_m", c.single_leg_std_m, in(0.005, 2.0), "m", "... of a single leg.");
  v.number("blob_std_m", c.blob_std_m, in(0.005, 2.0), "m", "... of a blob.");
  v.number("external_std_m", c.external_std_m, in(0.005, 2.0), "m", "... of an external observation (/ confidence).");
  v.number("initial_speed_std_mps", c.initial_speed_std_mps, in(0.01, 10.0), "m/s", "Velocity uncertainty of a new track.");
  v.number("gate_chi2", c.gate_chi2, in(0.1, 100.0), "", "Gate on the squared Mahalanobis distance (9.21: 99 %).");
  v.number("gate_max_distance_m", c.gate_max_distance_m, in(0.05, 5.0), "m", "Hard cap on the distance of a match.");
  v.integer("confirm_hits", c.confirm_hits, 1, 100, "Matched frames before a tentative track is confirmed.");
  v.number("tentative_timeout_s", c.tentative_timeout_s, in(0.01, 60.0), "s", "A tentative track without match is deleted.");
  v.number("confirmed_timeout_s", c.confirmed_timeout_s, in(0.01, 60.0), "s", "A confirmed track coasts this long.");
  v.number("tentative_cost_penalty", c.tentative_cost_penalty, in(0.0, 100.0), "",
           "Added to a tentative track's association cost (confirmed tracks win close calls).");
  v.number("birth_separation_m", c.birth_separation_m, in(0.0, 5.0), "m",
           "No new track is born this close to an existing track's prediction.");
  v.number("max_speed_mps", c.max_speed_mps, in(0.1, 20.0), "m/s", "People's velocity estimates are clamped to this.");
}

template <class V>
void fields(V& v, FollowedPersonConfig& c) {
  using schema::in;
  v.number("lost_after_s", c.lost_after_s, in(0.05, 30.0), "s", "The target is lost after this long without measurement.");
  v.number("reacquire_radius_m", c.reacquire_radius_m, in(0.05, 5.0), "m", "Re-acquisition gate: base radius ...");
  v.number("reacquire_growth_mps", c.reacquire_growth_mps, in(0.0, 5.0), "m/s", "... growth per second lost ...");
  v.number("reacquire_radius_max_m", c.reacquire_radius_max_m, in(0.05, 10.0), "m", "... and cap.");
  v.rule(c.reacquire_radius_max_m >= c.reacquire_radius_m, "reacquire_radius_max_m", c.reacquire_radius_max_m,
         "must be >= reacquire_radius_m");
  v.number("predict_horizon_s", c.predict_horizon_s, in(0.0, 10.0), "s", "The prediction runs the last velocity this long.");
  v.number("reacquire_timeout_s", c.reacquire_timeout_s, in(0.0, 600.0), "s",
           "After this long lost the target must be designated again.");
  v.number("ambiguity_radius_m", c.ambiguity_radius_m, in(0.0, 5.0), "m",
           "Lost next to somebody else this close: only its own track, an external tracker or the therapist "
           "re-acquires it.");
  v.number("designate_max_distance_m", c.designate_max_distance_m, in(0.1, 20.0), "m",
           "How far designate_nearest_behind() looks.");
}

inline constexpr schema::Option<CrutchSide> kCrutchSideNames[] = {{"right", CrutchSide::right},
                                                                  {"left", CrutchSide::left}};

template <class V>
void fields(V& v, FollowConfig& c) {
  using schema::in;
  v.choice("crutch_side", c.crutch_side, kCrutchSideNames, "The hand that holds the crutch; the robot walks on the other side.");
  v.number("ahead_m", c.ahead_m, in(-2.0, 3.0), "m", "The place ahead of the person (person's centre to base origin).");
  v.number("lateral_m", c.lateral_m, in(0.3, 3.0), "m", "The place to the free side (off the person's path).");
  v.number("min_lateral_m", c.min_lateral_m, in(0.3, 3.0), "m", "Beside a wall the side offset narrows to this.");
  v.rule(c.min_lateral_m <= c.lateral_m, "min_lateral_m", c.min_lateral_m, "must be <= lateral_m");
  v.number("place_clearance_m", c.place_clearance_m, in(0.0, 2.0), "m", "A place is usable when the map is this free round it.");
  v.number("proxemic_min_m", c.proxemic_min_m, in(0.1, 3.0), "m", "Never closer to the followed person or anyone else (footprint to centre).");
  v.number("proxemic_margin_m", c.proxemic_margin_m, in(0.0, 1.0), "m",
           "The proxemic guard keeps every tracked person this much further (the tracker's error).");
  v.number("proxemic_horizon_s", c.proxemic_horizon_s, in(0.1, 10.0), "s",
           "The proxemic guard avoids meetings within this time, each person keeping their pace.");
  v.number("passer_by_yield_speed_mps", c.passer_by_yield_speed_mps, in(0.0, 3.0), "m/s",
           "The proxemic guard gives way to a passer-by walking at the robot at least this fast.");
  v.number("band_min_m", c.band_min_m, in(0.1, 5.0), "m", "The follow band (footprint to the person's centre) ...");
  v.rule(c.band_min_m >= c.proxemic_min_m, "band_min_m", c.band_min_m, "must be >= proxemic_min_m");
  v.number("band_max_m", c.band_max_m, in(0.1, 10.0), "m", "... up to this.");
  v.rule(c.band_max_m > c.band_min_m, "band_max_m", c.band_max_m, "must be > band_min_m");
  const double place = std::hypot(c.ahead_m, c.lateral_m);
  v.rule(place >= c.band_min_m && place <= c.band_max_m, "ahead_m", c.ahead_m,
         "the place (ahead_m, lateral_m) must lie inside the band");
  v.number("position_gain", c.position_gain, in(0.01, 10.0), "1/s", "Gain of the pull toward the place.");
  v.number("yaw_gain", c.yaw_gain, in(0.01, 10.0), "1/s", "Yaw gain.");
  v.number("person_bearing_rad", c.person_bearing_rad, in(0.0, kPi), "rad",
           "The bearing at which the robot keeps the person (100.7 deg: the centre of the side lasers).");
  v.number("person_bearing_slack_rad", c.person_bearing_slack_rad, in(0.0, 0.5 * kPi), "rad",
           "While moving, the robot turns up to this far off person_bearing to keep its travel in view.");
  v.number("travel_view_rad", c.travel_view_rad, in(0.0, kPi), "rad", "Half the front view the travel is kept in.");
  v.number("travel_view_min_speed_mps", c.travel_view_min_speed_mps, in(0.0, 1.0), "m/s",
           "The turn toward the travel starts at this speed ...");
  v.number("travel_view_full_speed_mps", c.travel_view_full_speed_mps, in(0.0, 2.0), "m/s", "... and is whole from this one.");
  v.rule(c.travel_view_full_speed_mps >= c.travel_view_min_speed_mps + 0.01, "travel_view_full_speed_mps",
         c.travel_view_full_speed_mps, "must be >= travel_view_min_speed_mps + 0.01");
  v.number("stop_speed_mps", c.stop_speed_mps, in(0.0, 1.0), "m/s", "The person counts as stopped below this ...");
  v.number("walk_speed_mps", c.walk_speed_mps, in(0.0, 2.0), "m/s", "... and as walking again above this.");
  v.rule(c.walk_speed_mps >= c.stop_speed_mps, "walk_speed_mps", c.walk_speed_mps, "must be >= stop_speed_mps");
  v.number("lost_decel_mps2", c.lost_decel_mps2, in(0.01, 3.0), "m/s^2", "Losing the person: decelerate at this rate.");
}

template <class V>
void fields(V& v, FollowerConfig& c) {
  using schema::above;
  using schema::in;
  v.section("detector", "Leg detection on the horizontal lasers.", [&](auto& s) { fields(s, c.detector); });
  v.section("tracker", "The multi-person tracker.", [&](auto& s) { fields(s, c.tracker); });
  v.section("target", "The followed person.", [&](auto& s) { fields(s, c.target); });
  fields(v, c.follow);
  v.number("laser_timeout_s", c.laser_timeout_s, above(0.0, 5.0), "s", "A laser frame older than this is not used.");
  v.number("person_timeout_s", c.person_timeout_s, above(0.0, 5.0), "s", "An external person observation likewise.");
  v.number("look_behind_turn_rad", c.look_behind_turn_rad, in(0.0, kPi), "rad",
           "At the start the robot turns this far toward the crutch side so that a side laser sees behind.");
  v.number("map_gap_m", c.map_gap_m, in(0.0, 1.0), "m", "A leg candidate this close to a mapped obstacle is the building.");
  v.number("passer_by_radius_m", c.passer_by_radius_m, in(0.0, 1.0), "m",
           "A tracked passer-by counts as an obstacle of this radius, also where the lasers do not see it ...");
  v.number("passer_by_coast_s", c.passer_by_coast_s, in(0.0, 5.0), "s", "... while its track is this fresh.");
  v.number("compliance_midpoint_m", c.compliance_midpoint_m, above(0.0, 3.0), "m",
           "Follow mode's R_c(d) falls steepest here instead of at compliance.midpoint_m.");
  v.number("approach_time_s", c.approach_time_s, in(0.0, 5.0), "s",
           "The approach limit: free travel for stop distance + v T + braking along the command (0: off).");
  v.number("stop_leave_angle_rad", c.stop_leave_angle_rad, in(0.0, 1.5), "rad",
           "Follow mode's blend.stop_leave_angle_rad: no sliding along what the base all but touches.");
}

}  // namespace walkmate
