#include "walkmate/control/planner_config.hpp"

#include "control/control_fields.hpp"

namespace walkmate {

std::string check(const PlannerConfig& c) { return schema::check_fields(c, ""); }

}  // namespace walkmate
