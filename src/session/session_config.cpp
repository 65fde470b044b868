#include "walkmate/session/session_config.hpp"

#include <cmath>
#include <sstream>

#include "session/strings.hpp"
#include "walkmate/clearance/footprint.hpp"

namespace walkmate::session {

namespace {
// The first failing rule, in the project's "section.key = value: rule" form.
template <class T>
std::string fail(const char* key, T value, const char* rule) {
  std::ostringstream s;
  s << "session." << key << " = " << value << ": " << rule;
  return s.str();
}
bool positive(double v) {
  return std::isfinite(v) && v > 0.0;
}
bool non_negative(double v) {
  return std::isfinite(v) && v >= 0.0;
}
}  // namespace

std::vector<Vec2> default_footprint() {
  return pepper_shell_polygon();
}

std::string SessionConfig::check() const {
  if (!positive(moving_speed_mps)) return fail("moving_speed_mps", moving_speed_mps, "must be > 0");
  if (!non_negative(min_stop_s)) return fail("min_stop_s", min_stop_s, "must be >= 0");
  if (!positive(max_gap_s)) return fail("max_gap_s", max_gap_s, "must be > 0");
  if (!(push_confidence > 0.0 && push_confidence <= 1.0))
    return fail("push_confidence", push_confidence, "must be in (0, 1]");
  if (!positive(push_force_n)) return fail("push_force_n", push_force_n, "must be > 0");
  if (!non_negative(merge_gap_s)) return fail("merge_gap_s", merge_gap_s, "must be >= 0");
  if (!(takeover_compliance >= 0.0 && takeover_compliance <= 1.0))
    return fail("takeover_compliance", takeover_compliance, "must be in [0, 1]");
  if (!non_negative(takeover_toward_mps)) return fail("takeover_toward_mps", takeover_toward_mps, "must be >= 0");
  if (!positive(takeover_deviation_mps)) return fail("takeover_deviation_mps", takeover_deviation_mps, "must be > 0");
  if (!positive(takeover_deviation_radps))
    return fail("takeover_deviation_radps", takeover_deviation_radps, "must be > 0");
  if (!positive(path_spacing_m)) return fail("path_spacing_m", path_spacing_m, "must be > 0");
  if (!positive(path_period_s)) return fail("path_period_s", path_period_s, "must be > 0");
  if (path_capacity < 16) return fail("path_capacity", path_capacity, "must be >= 16");
  if (episode_capacity < 1) return fail("episode_capacity", episode_capacity, "must be >= 1");
  if (!non_negative(obstacle_near_m)) return fail("obstacle_near_m", obstacle_near_m, "must be >= 0");
  if (obstacle_capacity < 16) return fail("obstacle_capacity", obstacle_capacity, "must be >= 16");
  if (!footprint.empty() && footprint.size() < 3) return fail("footprint", footprint.size(), "must have at least 3 vertices");
  for (const Vec2& v : footprint) {
    if (!is_finite(v)) return fail("footprint", "(" + std::to_string(v.x) + ", " + std::to_string(v.y) + ")", "vertices must be finite");
  }
  if (!text::find_language(language)) {
    return fail("language", "\"" + language + "\"", ("must be one of: " + text::language_codes()).c_str());
  }
  return {};
}

}  // namespace walkmate::session
