// The session summary as JSON. Every figure carries its unit in the key (distance_m,
// walking_time_s, mean_force_n); positions are map-frame x_m/y_m; times are seconds from the
// session's start. JSON has no NaN/inf: such a figure is written as null.
#include <cmath>
#include <nlohmann/json.hpp>

#include "walkmate/session/session_report.hpp"

namespace walkmate::session {

namespace {
using nlohmann::json;

json num(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

json sighting(const ObstacleSighting& o) {
  if (!o.known) return nullptr;
  return {{"x_m", num(o.position.x)}, {"y_m", num(o.position.y)}, {"clearance_m", num(o.clearance_m)}};
}

json status_table(const std::vector<StatusTime>& v) {
  json j = json::object();
  for (const StatusTime& s : v) j[s.name] = {{"code", s.code}, {"count", s.episodes}, {"time_s", num(s.seconds)}};
  return j;
}
}  // namespace

std::string session_json_text(const SessionSummary& s, const SessionConfig& c, const SessionTruth* truth) {
  json j;
  j["format"] = "walkmate.session";
  j["version"] = 1;
  j["date"] = s.info.date.empty() ? json(nullptr) : json(s.info.date);
  j["patient_id"] = s.info.patient_id;
  j["profile_id"] = s.info.profile_id;
  j["mode"] = to_string(s.info.mode);
  j["language"] = c.language;
  j["session_time_s"] = num(s.session_time_s);
  j["walking_time_s"] = num(s.walking_time_s);
  j["distance_m"] = num(s.distance_m);
  j["mean_walking_speed_mps"] = num(s.mean_walking_speed_mps);
  j["max_speed_mps"] = num(s.max_speed_mps);

  json stops = json::array();
  for (const StopEpisode& e : s.stop_episodes)
    stops.push_back({{"start_s", num(e.start_s)},
                     {"duration_s", num(e.duration_s)},
                     {"x_m", num(e.position.x)},
                     {"y_m", num(e.position.y)}});
  j["stops"] = {{"count", s.stops},
                {"total_s", num(s.stopped_time_s)},
                {"mean_s", num(s.mean_stop_s)},
                {"longest_s", num(s.longest_stop_s)},
                {"episodes", stops}};

  j["pushes"] = {{"count", s.pushes},
                 {"time_s", num(s.pushing_time_s)},
                 {"mean_duration_s", num(s.mean_push_s)},
                 {"mean_force_n", num(s.mean_push_force_n)},
                 {"force_std_n", num(s.push_force_std_n)},
                 {"max_force_n", num(s.max_push_force_n)},
                 {"force_p50_n", num(s.push_force_p50_n)},
                 {"force_p90_n", num(s.push_force_p90_n)}};

  json takeovers = json::array();
  for (const TakeoverEpisode& e : s.takeover_episodes)
    takeovers.push_back({{"start_s", num(e.start_s)},
                         {"duration_s", num(e.duration_s)},
                         {"x_m", num(e.position.x)},
                         {"y_m", num(e.position.y)},
                         {"min_compliance", num(e.min_compliance)},
                         {"reason", to_string(e.reason)},
                         {"obstacle", sighting(e.obstacle)}});
  j["takeovers"] = {{"count", s.takeovers},
                    {"time_s", num(s.takeover_time_s)},
                    {"mean_compliance", num(s.mean_compliance)},
                    {"episodes", takeovers}};
  const double session = s.session_time_s > 0.0 ? s.session_time_s : 1.0;
  j["steering"] = {{"time_s", num(s.takeover_time_s)},
                   {"share_of_session", num(s.takeover_time_s / session)},
                   {"strong_time_s", num(s.strong_steering_time_s)},
                   {"strongest_robot_share", num(s.takeovers > 0 ? 1.0 - s.min_takeover_compliance : 0.0)},
                   {"mean_robot_share", num(1.0 - s.mean_compliance)}};

  j["statuses"] = status_table(s.statuses);
  j["safety_stops"] = status_table(s.safety_stops);
  j["fault_stops"] = status_table(s.fault_stops);
  json episodes = json::array();
  for (const StatusEpisode& e : s.status_episodes)
    episodes.push_back({{"status", to_string(e.status)},
                        {"code", static_cast<int>(e.status)},
                        {"kind", stage_of(e.status) == 2 ? "safety" : "fault"},
                        {"start_s", num(e.start_s)},
                        {"duration_s", num(e.duration_s)},
                        {"x_m", num(e.position.x)},
                        {"y_m", num(e.position.y)},
                        {"obstacle", sighting(e.obstacle)}});
  j["robot_stops"] = episodes;
  j["thermal"] = {
      {"thermal_stops", s.thermal_stops},
      {"thermal_stop_s", num(s.thermal_stop_s)},
      {"limited_count", s.thermal_limited},
      {"limited_s", num(s.thermal_limited_s)},
      {"warnings", s.thermal_warnings},
      {"warning_s", num(s.thermal_warning_s)},
      {"ask_less_load_s", num(s.ask_less_load_s)},
      {"max_knee_temperature_c", s.knee_temperature_known ? num(s.max_knee_temperature_c) : json(nullptr)},
      {"max_knee_temperature_t_s", s.knee_temperature_known ? num(s.max_knee_temperature_t_s) : json(nullptr)},
      {"knee_temperature_limit_c", num(s.info.knee_temperature_limit_c)}};
  j["min_clearance"] = s.clearance_known ? json{{"clearance_m", num(s.min_clearance_m)},
                                                {"t_s", num(s.min_clearance_t_s)},
                                                {"x_m", num(s.min_clearance_position.x)},
                                                {"y_m", num(s.min_clearance_position.y)},
                                                {"source", "robot_estimate"}}
                                         : json(nullptr);
  json near = json::array();
  for (const Vec2& p : s.obstacles_near) near.push_back({num(p.x), num(p.y)});
  j["obstacles_near"] = {{"within_m", num(c.obstacle_near_m)}, {"columns", {"x_m", "y_m"}}, {"points", near}};
  json person = json::array();
  for (const PathPoint& p : s.path) {
    if (p.person_known) person.push_back({num(p.t), num(p.person.x), num(p.person.y)});
  }
  j["person"] = {{"tracked_s", num(s.person_tracked_s)}, {"columns", {"t_s", "x_m", "y_m"}}, {"points", person}};
  j["truth"] = truth ? json{{"source", "simulator"},
                            {"min_clearance_m", num(truth->min_clearance_m)},
                            {"obstacles", truth->obstacles.size()},
                            {"people", truth->people_paths.size()}}
                     : json(nullptr);
  json points = json::array();
  for (const PathPoint& p : s.path)
    points.push_back({num(p.t), num(p.position.x), num(p.position.y), num(p.compliance), num(p.robot_steering)});
  j["path"] = {{"spacing_m", num(s.path_spacing_m)},
               {"columns", {"t_s", "x_m", "y_m", "compliance", "robot_steering"}},
               {"points", points}};
  j["cycles"] = s.cycles;
  j["pauses"] = s.pauses;
  j["dropped_episodes"] = s.dropped_episodes;
  j["config"] = {{"moving_speed_mps", c.moving_speed_mps},
                 {"min_stop_s", c.min_stop_s},
                 {"max_gap_s", c.max_gap_s},
                 {"push_confidence", c.push_confidence},
                 {"push_force_n", c.push_force_n},
                 {"merge_gap_s", c.merge_gap_s},
                 {"takeover_compliance", c.takeover_compliance},
                 {"takeover_toward_mps", c.takeover_toward_mps},
                 {"takeover_deviation_mps", c.takeover_deviation_mps},
                 {"takeover_deviation_radps", c.takeover_deviation_radps},
                 {"obstacle_near_m", c.obstacle_near_m},
                 {"language", c.language}};
  // The ids and the date come from the application: a byte that is not UTF-8 becomes U+FFFD
  // instead of failing the whole file.
  return j.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

}  // namespace walkmate::session
