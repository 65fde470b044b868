#include "walkmate/core/limits.hpp"

#include <cmath>
#include <sstream>

namespace walkmate {

std::string check(const MotionLimits& l) {
  const struct {
    const char* name;
    double value, hi;
  } all[] = {{"max_speed", l.max_speed, 0.83},
             {"max_accel", l.max_accel, 3.0},
             {"max_omega", l.max_omega, 2.0},
             {"max_alpha", l.max_alpha, 3.0}};
  for (const auto& f : all) {
    if (!std::isfinite(f.value) || f.value <= 0.0 || f.value > f.hi) {
      std::ostringstream s;
      s << "limits." << f.name << " = " << f.value << ": must be in (0, " << f.hi << "]";
      return s.str();
    }
  }
  return {};
}

}  // namespace walkmate
