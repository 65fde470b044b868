#include "walkmate/blending/blend_config.hpp"

#include "blending/blend_fields.hpp"

namespace walkmate {

std::string check(const BlendConfig& c) { return schema::check_fields(c, "blend"); }

}  // namespace walkmate
