#pragma once
// The node's controller configuration: the controller configuration file (config/walkmate.yaml,
// read by load_controller_config), then the node's own choices (the mode when given as a
// parameter, the therapist's initial lock, how the planner runs). ROS-free, so that a ROS 2 node
// reads the same file the same way.
#include <string>

#include "walkmate/controller/controller_config.hpp"
#include "walkmate/controller/shared_controller.hpp"

namespace walkmate::naoqi {

struct NodeOptions {
  ControlMode mode = ControlMode::assisted;
  bool start_locked = true;        ///< motion locked until the therapist unlocks it
  /// Plan on the step's thread at 5 Hz of step time (deterministic: a replayed bag gives the
  /// recorded commands) instead of the worker thread (the robot's default).
  bool inline_planning = false;
  unsigned long planning_seed = 0; ///< 0: the planning configuration's default
  double planning_time_budget_s = 0.0;  ///< 0: the planning configuration's default
};

/// Reads the controller configuration file (empty path: the defaults), with the sensor layout
/// and patient profile it names. The one place the node calls the configuration loader. Throws
/// InputError naming the file, line, key, value and rule.
SharedControllerConfig load_node_controller_config(const std::string& path);

/// The file's configuration with the node's options applied (mode, initial lock, planner
/// thread or inline, planning seed and budget); nothing else of the file changes.
SharedControllerConfig controller_config(const SharedControllerConfig& file, const NodeOptions& options);

/// "assisted", "non_assisted" or "follow"; false for anything else.
bool parse_mode(const std::string& text, ControlMode& mode);

}  // namespace walkmate::naoqi
