#include "walkmate_ros/node_config.hpp"

#include "walkmate/intent/patient_profile.hpp"
#include "walkmate/perception/sensor_layout_io.hpp"

namespace walkmate::naoqi {

PlannerConfig load_node_planner_config(const std::string& path) {
  if (path.empty()) return PlannerConfig{};
  return load_planner_config(path);
}

SharedControllerConfig controller_config(const PlannerConfig& planner, const NodeOptions& options) {
  SharedControllerConfig c;
  c.mode = options.mode;
  c.planner = planner;
  if (!planner.sensor_layout.empty()) c.layout = load_sensor_layout(planner.sensor_layout);
  if (!planner.patient_profile.empty()) c.patient = intent::load_patient_profile(planner.patient_profile);
  c.intent.limits = planner.limits;
  c.intent.supervision.start_locked = options.start_locked;
  c.follower.follow.max_speed_mps = planner.limits.max_speed;
  c.inline_planning = options.inline_planning;
  if (options.planning_seed != 0) c.planning.seed = options.planning_seed;
  if (options.planning_time_budget_s > 0.0) c.planning.time_budget = options.planning_time_budget_s;
  return c;
}

bool parse_mode(const std::string& text, ControlMode& mode) {
  if (text == "assisted") {
    mode = ControlMode::assisted;
  } else if (text == "non_assisted") {
    mode = ControlMode::non_assisted;
  } else if (text == "follow") {
    mode = ControlMode::follow;
  } else {
    return false;
  }
  return true;
}

}  // namespace walkmate::naoqi
