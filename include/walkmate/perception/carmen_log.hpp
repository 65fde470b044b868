#pragma once
// CARMEN text logs (Radish data sets such as maps/laser/*.log): the FLASER records, i.e. front
// laser scans with their SLAM-corrected poses.
#include <cstddef>
#include <string>
#include <vector>

#include "walkmate/core/geometry.hpp"
#include "walkmate/perception/live_map.hpp"

namespace walkmate {

/// One FLASER record: n ranges (m), beam i at theta - pi/2 + i * pi / n (counter-clockwise from
/// the robot's right), pose = the corrected x y theta of the laser, stamp = ipc_timestamp (s).
struct CarmenScan {
  double stamp = 0.0;
  Pose2 pose;
  std::vector<float> ranges;
  int line = 0;  ///< 1-based line in the file
};

struct CarmenLog {
  std::vector<CarmenScan> scans;
  std::size_t ignored_lines = 0;  ///< ODOM, NEFF, PARAM, comments, blank and other record types
};

/// CARMEN reads about 80-81.9 m when a beam saw nothing.
inline constexpr double kCarmenNoReturnM = 80.0;

/// Reads every FLASER record of a CARMEN log. A malformed FLASER line (wrong field count, a
/// field that is not a number, a non-finite pose, a negative range) throws InputError naming
/// the file, the line and the field (e.g. "r_17", "theta"); so does a log without FLASER records.
/// Other record types are skipped and counted.
CarmenLog read_carmen_log(const std::string& path);

/// The scan as LiveMap input: CARMEN's beam angles, no-return at kCarmenNoReturnM (such beams
/// are skipped, not carved), the laser plane at height_m. The view points into scan.ranges (keep scan alive while using it).
ScanView carmen_scan_view(const CarmenScan& scan, double height_m);

}  // namespace walkmate
