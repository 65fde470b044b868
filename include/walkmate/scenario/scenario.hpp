#pragma once
// A corridor-benchmark scenario, as specified in the scenario contract (docs/scenarios.md v1):
// the building, the start, the mode, where the simulated person wants to go and who that person
// is, the obstacles that are in the world but not in the robot's map, limits and injected faults.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "walkmate/core/error.hpp"
#include "walkmate/core/geometry.hpp"
#include "walkmate/core/modes.hpp"

namespace walkmate {

enum class UserProfile { steady, fatigue, tremor, hemiplegic, heavy_leaner, crutch };

const char* to_string(UserProfile p) noexcept;

/// A recorded walk to replay (ETH/UCY format: tab-separated "frame id x y").
struct TrackSpec {
  std::string file;          ///< as written in the scenario
  std::string path;          ///< resolved against the scenario's folder
  long long id = 0;          ///< pedestrian id in that file
  double frame_dt = 0.04;    ///< seconds per frame number (0.4 s per 10 frames)
  double time_scale = 1.0;   ///< recorded time is multiplied by this (2.0 = half speed)
  Pose2 transform{};         ///< recorded (x, y) rotated by yaw, then shifted
};

/// Extension (issue 9): a recorded scene's other pedestrians brought in as moving obstacles.
/// Each is a disc that replays its walk on the scene's clock (time 0 = start_frame, reached
/// when the person starts walking), present only while its recording runs. Defaults come from
/// user.track when one is given.
struct CrowdSpec {
  std::string file;                    ///< as written (default: user.track.file)
  std::string path;                    ///< resolved against the scenario's folder
  double frame_dt = 0.04;              ///< default: user.track.frame_dt
  double time_scale = 1.0;             ///< default: user.track.time_scale
  Pose2 transform{};                   ///< default: user.track.transform
  std::optional<double> start_frame;   ///< recording frame at the scene's time 0 (default: the
                                       ///< user's track's first frame, else the file's first)
  double radius = 0.25;                ///< each pedestrian's body (m)
  std::vector<long long> exclude;      ///< ids left out (the user's own id always is)
  std::optional<long long> max_people; ///< keep at most this many (nearest to the user first)
  std::optional<double> within_m;      ///< keep only those who come this close to the user at
                                       ///< the same recorded time (needs user.track)
};

struct UserSpec {
  UserProfile profile = UserProfile::steady;
  double force_scale = 1.0;            ///< multiplies the profile's push force
  std::optional<double> speed;         ///< preferred speed (m/s); profile default when absent
  ContactPoint contact = ContactPoint::back;
  std::optional<Vec2> start;           ///< follow mode: where the person starts
  std::optional<TrackSpec> track;      ///< follow mode: replay a recorded walk
};

struct TimedWaypoint {
  double x = 0.0, y = 0.0, t = 0.0;
};

struct ObstacleSpec {
  enum class Type { box, cylinder, moving };
  Type type = Type::box;
  Pose2 pose{};                         ///< box/cylinder centre (yaw used by boxes)
  double size_x = 0.0, size_y = 0.0;    ///< box extents (m)
  double radius = 0.0;                  ///< cylinder and moving obstacle radius (m)
  std::vector<TimedWaypoint> waypoints; ///< moving: piecewise linear in time, holds at the ends
};

struct LimitsSpec {
  double max_speed = 0.35;  ///< m/s, the clinical trial's
  double max_accel = 0.3;   ///< m/s^2
};

struct FaultSpec {
  enum class Kind { dropout, stale, noise, ghost, freeze };
  std::string sensor;  ///< laser_front | laser_left | laser_right | sonar_front | sonar_back | ...
  double from = 0.0, to = 0.0;
  Kind kind = Kind::dropout;
};

struct ExpectSpec {
  std::optional<bool> success;
  std::optional<long long> collisions;
  std::optional<double> min_clearance_m;  ///< extension: at least this much true clearance
  std::optional<double> min_agreement;    ///< extension: at least this mean agreement
  std::optional<double> max_time_s;       ///< extension: reached the goal within this time
};

struct Scenario {
  int version = 1;
  std::string name;
  /// Extension (issue 19): what sort of walk this is (e.g. the generator's pushed_obstacles),
  /// carried into results.json so that a campaign can be read by kind. Empty when not given.
  std::string kind;
  std::string file;        ///< the scenario file's path, as given
  std::string map;         ///< as written
  std::string map_path;    ///< resolved against the scenario's folder
  Pose2 start{};
  ControlMode mode = ControlMode::assisted;
  std::vector<Vec2> route;
  double goal_tolerance = 0.5;
  double duration = 180.0;
  std::uint64_t seed = 0;
  UserSpec user;
  std::vector<ObstacleSpec> obstacles;
  std::optional<CrowdSpec> crowd;  ///< extension: a recorded scene's other pedestrians
  LimitsSpec limits;
  std::vector<FaultSpec> faults;
  ExpectSpec expect;
};

/// The sensor names a fault may name.
const std::vector<std::string>& fault_sensor_names();

/// Reads and checks a scenario file. Throws InputError naming the file, key, value and reason.
/// Checks the form of every field, not the referenced files (see validate_scenario).
Scenario load_scenario(const std::string& path);
/// As load_scenario(), from text (path is used in messages). Throws the first problem met in
/// reading order (a bad key before a missing one that is only known at the end).
Scenario parse_scenario(const std::string& yaml_text, const std::string& path);
/// Reads a scenario and lists, in the file's order, every problem of its form that the rest of
/// the file can still be read around: each key and each list entry is read on its own. A YAML
/// syntax error is the file's one problem. The scenario is complete only when problems is empty.
Scenario parse_scenario(const std::string& yaml_text, const std::string& path, std::vector<InputError>& problems);

/// Everything load_scenario() checks, plus the referenced files: the map loads and the start
/// and route lie inside it, the start is not inside a wall, a replayed track exists and holds
/// the pedestrian id. Returns every problem found, each as "file:line:column: key = 'value':
/// reason" (empty: valid); never throws.
std::vector<std::string> validate_scenario(const std::string& path);

/// Scenario files named by paths: files as given, folders searched recursively for *.yaml,
/// sorted. A path that does not exist is reported in missing.
std::vector<std::string> find_scenario_files(const std::vector<std::string>& paths,
                                             std::vector<std::string>* missing = nullptr);

}  // namespace walkmate
