#pragma once
// The node's controller configuration: the planner configuration file, then the node's own
// choices (mode, the therapist's initial lock, how the planner runs). ROS-free, so that a ROS 2
// node reads the same file the same way.
#include <string>

#include "walkmate/control/planner_config.hpp"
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

/// Reads the configuration file (empty path: the defaults). The one place the node calls the
/// configuration loader. Throws InputError naming the file, key and value.
PlannerConfig load_node_planner_config(const std::string& path);

/// The shared controller's configuration from the file's planner configuration and the node's
/// options: the sensor layout and patient profile it names are loaded, the intent and follow
/// limits follow the planner's motion limits (as walkmate-bench's blend controller sets them).
SharedControllerConfig controller_config(const PlannerConfig& planner, const NodeOptions& options);

/// "assisted", "non_assisted" or "follow"; false for anything else.
bool parse_mode(const std::string& text, ControlMode& mode);

}  // namespace walkmate::naoqi
