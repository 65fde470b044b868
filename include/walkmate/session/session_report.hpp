#pragma once
// The session summary as text: JSON (units in every key name: distance_m, walking_time_s, ...)
// and an SVG picture a person opens in a browser. SessionRecorder writes both atomically.
#include <string>

#include "walkmate/map/occupancy_grid.hpp"
#include "walkmate/session/session_config.hpp"
#include "walkmate/session/session_summary.hpp"

namespace walkmate::session {

/// The JSON document (format "walkmate.session", version 1), with the thresholds it used.
std::string session_json_text(const SessionSummary& s, const SessionConfig& config);

/// The SVG: map in grey (when given), the path coloured by R_c (green 1 .. red 0), takeovers
/// (red rings, numbered), stops (blue squares), the closest approach, a legend and the
/// headline numbers.
std::string session_svg_text(const SessionSummary& s, const OccupancyGrid* map, const std::string& title);

}  // namespace walkmate::session
