#pragma once
// The session summary as text: JSON (units in every key name: distance_m, walking_time_s, ...)
// and an SVG picture a person opens in a browser. SessionRecorder writes both atomically.
// docs/session-summary.md describes every field and what the picture shows.
#include <limits>
#include <string>
#include <vector>

#include "walkmate/core/geometry.hpp"
#include "walkmate/map/occupancy_grid.hpp"
#include "walkmate/session/session_config.hpp"
#include "walkmate/session/session_summary.hpp"

namespace walkmate::session {

/// What a simulator knows and the robot does not. Optional: on the robot there is none. The
/// summary shows it next to the robot's own estimates, each labelled as what it is.
struct SessionTruth {
  /// The true footprint's closest approach to anything (results.json's min_clearance_m).
  double min_clearance_m = std::numeric_limits<double>::quiet_NaN();
  /// Obstacles that are not in the robot's map (chairs, boxes, pillars): outlines, map frame.
  std::vector<std::vector<Vec2>> obstacles;
  /// People and moving obstacles the robot met: their paths, map frame.
  std::vector<std::vector<Vec2>> people_paths;
};

/// The JSON document (format "walkmate.session", version 1), with the thresholds it used.
std::string session_json_text(const SessionSummary& s, const SessionConfig& config,
                              const SessionTruth* truth = nullptr);

/// The SVG in config.language: the map in grey (when given), the path coloured by how much the
/// robot steered, the obstacles it sensed close by and what it steered round or stopped for,
/// stops, the closest approach, a legend and the session's story in sentences.
std::string session_svg_text(const SessionSummary& s, const SessionConfig& config, const OccupancyGrid* map,
                             const std::string& title, const SessionTruth* truth = nullptr);

}  // namespace walkmate::session
