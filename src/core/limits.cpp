#include "walkmate/core/limits.hpp"

#include "core/core_fields.hpp"

namespace walkmate {

std::string check(const MotionLimits& l) { return schema::check_fields(l, "limits"); }

}  // namespace walkmate
