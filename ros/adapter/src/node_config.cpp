#include "walkmate_ros/node_config.hpp"


namespace walkmate::naoqi {

SharedControllerConfig load_node_controller_config(const std::string& path) {
  if (path.empty()) return SharedControllerConfig{};
  return load_controller_config(path);
}

SharedControllerConfig controller_config(const SharedControllerConfig& file, const NodeOptions& options) {
  SharedControllerConfig c = file;
  c.mode = options.mode;
  c.intent.supervision.start_locked = options.start_locked;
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
