#pragma once
// `walkmate-bench run SCENARIO --bag FILE`: one simulated walk written as a rosbag with Pepper's
// topics, as naoqi_driver names them, plus the in-process step's commands and statuses under
// /walkmate/reference/ so that a replay through the node can be compared with them. ROS-free
// interface: walkmate-bench includes it only when ROS 1 was found.
#include <string>

namespace walkmate::bench {

/// Runs the scenario once (its file's seed) with the controller (empty: the scenario's default)
/// and writes the bag. Returns the exit status: 0 written, 2 the scenario could not run or the
/// bag could not be written (the reason on stderr).
int write_walk_bag(const std::string& scenario_file, const std::string& controller, const std::string& bag_path);

}  // namespace walkmate::bench
