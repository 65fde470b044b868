#include "walkmate/safety/safety_config.hpp"

#include "safety/safety_fields.hpp"

namespace walkmate {

std::string check(const SafetyConfig& c) { return schema::check_fields(c, "safety"); }

}  // namespace walkmate
