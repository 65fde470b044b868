#include "walkmate/scenario/scenario.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/yaml_fields.hpp"
#include "walkmate/core/error.hpp"
#include "walkmate/map/occupancy_grid.hpp"
#include "walkmate/scenario/crowd.hpp"
#include "walkmate/scenario/pedestrian_tracks.hpp"

namespace walkmate {

namespace fs = std::filesystem;

const char* to_string(UserProfile p) noexcept {
  switch (p) {
    case UserProfile::steady: return "steady";
    case UserProfile::fatigue: return "fatigue";
    case UserProfile::tremor: return "tremor";
    case UserProfile::hemiplegic: return "hemiplegic";
    case UserProfile::heavy_leaner: return "heavy_leaner";
    case UserProfile::crutch: return "crutch";
  }
  return "?";
}

const std::vector<std::string>& fault_sensor_names() {
  static const std::vector<std::string> names = {
      "laser_front", "laser_left",    "laser_right", "sonar_front", "sonar_back", "infrared_left",
      "infrared_right", "bumpers",     "joints",      "odometry",    "touch",      "person"};
  return names;
}

namespace {

std::string resolve(const std::string& scenario_path, const std::string& relative) {
  fs::path p(relative);
  if (p.is_relative()) p = fs::path(scenario_path).parent_path() / p;
  return p.lexically_normal().string();
}

// Every reader below reads each key inside problems.check(), so that one bad key costs only
// itself: the others are still read and their problems reported with it (validate lists them
// all). A key that depends on another is read only when that one was.

Pose2 read_pose(const yaml::Fields& f, bool yaw_required) {
  Pose2 p{f.number("x"), f.number("y"), yaw_required ? f.number("yaw") : f.number("yaw", 0.0)};
  f.finish();
  return p;
}

Vec2 read_point(const yaml::Fields& f) {
  Vec2 p{f.number("x"), f.number("y")};
  f.finish();
  return p;
}

TrackSpec read_track(const yaml::Fields& f, const std::string& scenario_path, yaml::Problems& problems) {
  TrackSpec t;
  problems.check([&] {
    t.file = f.text("file");
    t.path = resolve(scenario_path, t.file);
  });
  problems.check([&] { t.id = f.integer("id"); });
  problems.check([&] { t.frame_dt = f.number_in("frame_dt", 0.04, 1e-6, 10.0); });
  problems.check([&] { t.time_scale = f.number_in("time_scale", 1.0, 1e-3, 1000.0); });
  problems.check([&] {
    if (auto tf = f.optional_map("transform")) t.transform = read_pose(*tf, false);
  });
  f.finish(problems);
  return t;
}

UserSpec read_user(const yaml::Fields& f, const std::string& scenario_path, yaml::Problems& problems) {
  UserSpec u;
  problems.check([&] {
    const std::string profile =
        f.choice("profile", "steady", {"steady", "fatigue", "tremor", "hemiplegic", "heavy_leaner", "crutch"});
    static const std::pair<const char*, UserProfile> kProfiles[] = {
        {"steady", UserProfile::steady},         {"fatigue", UserProfile::fatigue},
        {"tremor", UserProfile::tremor},         {"hemiplegic", UserProfile::hemiplegic},
        {"heavy_leaner", UserProfile::heavy_leaner}, {"crutch", UserProfile::crutch}};
    for (const auto& [name, value] : kProfiles) {
      if (profile == name) u.profile = value;
    }
  });
  problems.check([&] { u.force_scale = f.number_in("force_scale", 1.0, 0.01, 10.0); });
  problems.check([&] {
    if (f.has("speed")) u.speed = f.number_in("speed", 0.01, 2.0);
  });
  problems.check([&] {
    // choice() accepts only these names, so the parse always succeeds.
    u.contact = *contact_from_string(f.choice("contact", "back", {"back", "front_shoulders", "neck"}));
  });
  problems.check([&] {
    if (auto s = f.optional_map("start")) u.start = read_point(*s);
  });
  problems.check([&] {
    if (auto t = f.optional_map("track")) u.track = read_track(*t, scenario_path, problems);
  });
  f.finish(problems);
  return u;
}

// crowd (optional extension, issue 9): a recorded scene's other pedestrians as moving discs;
// the keys and their defaults are in docs/scenarios.md ("Extensions to the scenario file").
CrowdSpec read_crowd(const yaml::Fields& f, const std::string& scenario_path, const std::optional<TrackSpec>& track,
                     yaml::Problems& problems) {
  CrowdSpec c;
  if (track) {
    c.file = track->file;
    c.frame_dt = track->frame_dt;
    c.time_scale = track->time_scale;
    c.transform = track->transform;
  }
  problems.check([&] {
    c.file = track ? f.text("file", c.file) : f.text("file");
    if (c.file.empty()) f.fail("file", "", "must not be empty");
    c.path = resolve(scenario_path, c.file);
  });
  problems.check([&] { c.frame_dt = f.number_in("frame_dt", c.frame_dt, 1e-6, 10.0); });
  problems.check([&] { c.time_scale = f.number_in("time_scale", c.time_scale, 1e-3, 1000.0); });
  problems.check([&] {
    if (auto tf = f.optional_map("transform")) c.transform = read_pose(*tf, false);
  });
  problems.check([&] { c.start_frame = f.optional_number("start_frame"); });
  problems.check([&] { c.radius = f.number_in("radius", 0.25, 0.05, 1.0); });
  problems.check([&] {
    if (!f.has("exclude")) return;
    for (const double id : f.numbers("exclude")) {
      // Beyond 2^53 an id is not exact, and casting 1e300 to long long is undefined behaviour
      // (a fuzzing finding, tests/regressions).
      if (id != std::floor(id) || std::fabs(id) > 9007199254740992.0) {
        f.fail("exclude", std::to_string(id), "pedestrian ids are whole numbers of at most 2^53");
      }
      c.exclude.push_back(static_cast<long long>(id));
    }
  });
  problems.check([&] {
    if (f.has("max_people")) c.max_people = f.integer_in("max_people", 1, 1, 100000);
  });
  problems.check([&] {
    if (f.has("within_m")) c.within_m = f.number_in("within_m", 0.0, 1000.0);
  });
  f.finish(problems);
  return c;
}

// An obstacle's keys depend on its type, so an obstacle whose type cannot be read is reported
// once, by its type.
ObstacleSpec read_obstacle(const yaml::Fields& f, yaml::Problems& problems) {
  ObstacleSpec o;
  std::string type;
  if (!problems.check([&] { type = f.choice("type", {"box", "cylinder", "moving"}); })) return o;
  if (type == "box") {
    o.type = ObstacleSpec::Type::box;
    problems.check([&] { o.pose.x = f.number("x"); });
    problems.check([&] { o.pose.y = f.number("y"); });
    problems.check([&] { o.pose.yaw = f.number("yaw", 0.0); });
    problems.check([&] { o.size_x = f.number_in("size_x", 1e-3, 100.0); });
    problems.check([&] { o.size_y = f.number_in("size_y", 1e-3, 100.0); });
  } else if (type == "cylinder") {
    o.type = ObstacleSpec::Type::cylinder;
    problems.check([&] { o.pose.x = f.number("x"); });
    problems.check([&] { o.pose.y = f.number("y"); });
    problems.check([&] { o.radius = f.number_in("radius", 1e-3, 50.0); });
  } else {
    o.type = ObstacleSpec::Type::moving;
    problems.check([&] { o.radius = f.number_in("radius", 0.25, 1e-3, 10.0); });
    problems.check([&] {
      const std::vector<yaml::Fields> wps = f.maps("waypoints");
      if (wps.empty()) f.fail("waypoints", "", "a moving obstacle needs at least one waypoint {x, y, t}");
      for (const yaml::Fields& w : wps) {
        problems.check([&] {
          TimedWaypoint p{w.number("x"), w.number("y"), w.number("t")};
          w.finish();
          if (!o.waypoints.empty() && p.t <= o.waypoints.back().t) {
            w.fail("t", std::to_string(p.t), "waypoint times must increase");
          }
          o.waypoints.push_back(p);
        });
      }
    });
    if (!o.waypoints.empty()) o.pose = Pose2{o.waypoints.front().x, o.waypoints.front().y, 0.0};
  }
  f.finish(problems);
  return o;
}

FaultSpec read_fault(const yaml::Fields& f, yaml::Problems& problems) {
  FaultSpec fault;
  problems.check([&] {
    fault.sensor = f.text("sensor");
    const auto& names = fault_sensor_names();
    if (std::find(names.begin(), names.end(), fault.sensor) == names.end()) {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : " | ") + n;
      f.fail("sensor", fault.sensor, "unknown sensor; expected one of: " + list);
    }
  });
  const bool from_read = problems.check([&] { fault.from = f.number_in("from", 0.0, 1e9); });
  problems.check([&] {
    fault.to = f.number_in("to", 0.0, 1e9);
    if (from_read && fault.to < fault.from) f.fail("to", std::to_string(fault.to), "must not be before 'from'");
  });
  problems.check([&] {
    const std::string kind = f.choice("kind", {"dropout", "stale", "noise", "ghost", "freeze"});
    fault.kind = kind == "dropout" ? FaultSpec::Kind::dropout
                 : kind == "stale" ? FaultSpec::Kind::stale
                 : kind == "noise" ? FaultSpec::Kind::noise
                 : kind == "ghost" ? FaultSpec::Kind::ghost
                                   : FaultSpec::Kind::freeze;
  });
  f.finish(problems);
  return fault;
}

ExpectSpec read_expect(const yaml::Fields& e, yaml::Problems& problems) {
  ExpectSpec x;
  problems.check([&] {
    if (e.has("success")) x.success = e.flag("success", true);
  });
  problems.check([&] {
    if (e.has("collisions")) x.collisions = e.integer_in("collisions", 0, 0, 1000000);
  });
  problems.check([&] { x.min_clearance_m = e.optional_number("min_clearance_m"); });
  problems.check([&] { x.min_agreement = e.optional_number("min_agreement"); });
  problems.check([&] { x.max_time_s = e.optional_number("max_time_s"); });
  e.finish(problems);
  return x;
}

// Each entry of a list is read on its own: a bad entry does not hide the next one's problems.
template <class ReadEntry>
void read_entries(const yaml::Fields& f, const std::string& key, yaml::Problems& problems, ReadEntry&& read_entry) {
  problems.check([&] {
    for (const yaml::Fields& entry : f.maps(key)) problems.check([&] { read_entry(entry); });
  });
}

Scenario read_scenario(const yaml::Fields& f, const std::string& path, yaml::Problems& problems) {
  Scenario s;
  s.file = path;
  problems.check([&] {
    // Compared before narrowing: static_cast<int>(4294967297) is 1 (a fuzzing finding).
    const long long version = f.integer("version");
    if (version != 1) f.fail("version", std::to_string(version), "unsupported version (this reader knows 1)");
  });
  problems.check([&] {
    s.name = f.text("name");
    if (s.name.empty()) f.fail("name", "", "must not be empty");
  });
  problems.check([&] {
    s.kind = f.text("kind", "");
    for (const char c : s.kind) {
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) {
        f.fail("kind", s.kind, "a kind is one word of letters, digits, '_' and '-' (e.g. pushed_obstacles)");
      }
    }
  });
  problems.check([&] {
    s.map = f.text("map");
    s.map_path = resolve(path, s.map);
  });
  problems.check([&] { s.start = read_pose(f.map("start"), false); });
  problems.check([&] {
    s.mode = *control_mode_from_string(f.choice("mode", {"assisted", "non_assisted", "follow"}));
  });
  read_entries(f, "route", problems, [&](const yaml::Fields& p) { s.route.push_back(read_point(p)); });
  problems.check([&] { s.goal_tolerance = f.number_in("goal_tolerance", 0.5, 0.01, 100.0); });
  problems.check([&] { s.duration = f.number_in("duration", 180.0, 0.1, 7.0 * 24 * 3600); });
  problems.check([&] { s.seed = static_cast<std::uint64_t>(f.integer_in("seed", 0, 0, (1LL << 53))); });
  problems.check([&] {
    if (auto u = f.optional_map("user")) s.user = read_user(*u, path, problems);
  });
  read_entries(f, "obstacles", problems,
               [&](const yaml::Fields& o) { s.obstacles.push_back(read_obstacle(o, problems)); });
  problems.check([&] {
    if (auto c = f.optional_map("crowd")) s.crowd = read_crowd(*c, path, s.user.track, problems);
  });
  problems.check([&] {
    auto l = f.optional_map("limits");
    if (!l) return;
    problems.check([&] { s.limits.max_speed = l->number_in("max_speed", 0.35, 0.01, 0.83); });
    problems.check([&] { s.limits.max_accel = l->number_in("max_accel", 0.3, 0.01, 3.0); });
    l->finish(problems);
  });
  read_entries(f, "faults", problems, [&](const yaml::Fields& fault) { s.faults.push_back(read_fault(fault, problems)); });
  problems.check([&] {
    if (auto e = f.optional_map("expect")) s.expect = read_expect(*e, problems);
  });
  f.finish(problems);

  if (problems.clean("route") && problems.clean("user.track") && s.route.empty() && !s.user.track) {
    problems.check(
        [&] { f.fail("route", "", "is required (a list of {x, y}) unless user.track gives a recorded walk"); });
  }
  if (problems.clean("mode") && s.user.track && s.mode != ControlMode::follow) {
    problems.check([&] { f.fail("user.track", "", "a recorded track is only for follow mode (mode: follow)"); });
  }
  s.version = 1;
  return s;
}

}  // namespace

namespace {
// The scenario and its problems in the order the keys are read (the order of the checks).
Scenario read_text(const std::string& yaml_text, const std::string& path, yaml::Problems& found) {
  Scenario s;
  found.check([&] {
    const YAML::Node root = yaml::load_string(yaml_text, path);
    const yaml::Fields f(root, path);
    s = read_scenario(f, path, found);
  });
  return s;
}
}  // namespace

Scenario parse_scenario(const std::string& yaml_text, const std::string& path, std::vector<InputError>& problems) {
  yaml::Problems found;
  Scenario s = read_text(yaml_text, path, found);
  problems = found.errors();
  // In the file's order, whatever order the keys were read in (problems without a line first).
  std::stable_sort(problems.begin(), problems.end(), [](const InputError& a, const InputError& b) {
    return a.line() != b.line() ? a.line() < b.line() : a.column() < b.column();
  });
  return s;
}

// The first problem in reading order: the one a reader that stops at the first problem meets
// (a missing route, found after every key was read, comes after a bad mode whatever the lines).
Scenario parse_scenario(const std::string& yaml_text, const std::string& path) {
  yaml::Problems found;
  Scenario s = read_text(yaml_text, path, found);
  if (!found.empty()) throw found.errors().front();
  return s;
}

Scenario load_scenario(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  if (!in) throw InputError(path, "", "", fs::exists(path, ec) ? "cannot read the scenario file" : "no such scenario file");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_scenario(text, path);
}

namespace {
void check_octomap_header(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::string first;
  std::getline(in, first);
  if (first.rfind("# Octomap OcTree", 0) != 0) {
    throw InputError(file, "header", first.substr(0, 40), "not an OctoMap file (expected '# Octomap OcTree ...')");
  }
}
}  // namespace

namespace {
// The files a scenario names, each check on its own so that all their problems are listed; a
// check runs only when the keys it reads were read without a problem.
void check_referenced_files(const Scenario& s, const std::vector<InputError>& form, yaml::Problems& problems) {
  yaml::Problems form_problems;
  for (const InputError& e : form) form_problems.add(e);
  const std::string& path = s.file;
  // A problem of the whole file (a syntax error, a document that is not a map) leaves nothing
  // read, so nothing to follow.
  if (std::any_of(form.begin(), form.end(), [](const InputError& e) { return e.key().empty(); })) return;
  if (form_problems.clean("map")) {
    problems.check([&] {
      std::error_code map_ec;
      if (!fs::exists(s.map_path, map_ec)) {
        throw InputError(path, "map", s.map, "the map file " + s.map_path + " does not exist");
      }
      const std::string ext = fs::path(s.map_path).extension().string();
      if (ext == ".bt" || ext == ".ot") {
        check_octomap_header(s.map_path);
        return;
      }
      if (ext != ".yaml" && ext != ".yml") {
        throw InputError(path, "map", s.map, "unknown map format (expected a map_server .yaml or an OctoMap .bt/.ot)");
      }
      const OccupancyGrid grid = load_map_server(s.map_path);
      int c = 0, r = 0;
      if (form_problems.clean("start")) {
        problems.check([&] {
          const std::string at = std::to_string(s.start.x) + ", " + std::to_string(s.start.y);
          if (!grid.world_to_cell(s.start.position(), c, r)) {
            throw InputError(path, "start", at, "lies outside the map " + s.map);
          }
          if (grid.at(c, r) == Cell::occupied) {
            throw InputError(path, "start", at, "lies in an occupied cell of the map " + s.map);
          }
        });
      }
      if (form_problems.clean("route")) {
        for (std::size_t i = 0; i < s.route.size(); ++i) {
          if (!grid.world_to_cell(s.route[i], c, r)) {
            problems.add(InputError(path, "route[" + std::to_string(i) + "]",
                                    std::to_string(s.route[i].x) + ", " + std::to_string(s.route[i].y),
                                    "lies outside the map " + s.map));
          }
        }
      }
    });
  }
  const bool track_read = form_problems.clean("user.track");
  if (track_read && s.user.track) {
    problems.check([&] {
      const PedestrianTracks tracks = load_pedestrian_tracks(s.user.track->path);
      const auto it = tracks.by_id.find(s.user.track->id);
      if (it == tracks.by_id.end()) {
        throw InputError(path, "user.track.id", std::to_string(s.user.track->id),
                         "no pedestrian with this id in " + s.user.track->file);
      }
      if (it->second.size() < 2) {
        throw InputError(path, "user.track.id", std::to_string(s.user.track->id),
                         "the recorded track has fewer than 2 samples");
      }
    });
  }
  if (track_read && form_problems.clean("crowd") && s.crowd) {
    problems.check([&] {
      std::error_code crowd_ec;
      if (!fs::exists(s.crowd->path, crowd_ec)) {
        throw InputError(path, "crowd.file", s.crowd->file, "the pedestrian file " + s.crowd->path + " does not exist");
      }
      (void)load_crowd(s);  // reads the file, checks the excluded ids and that somebody is left
    });
  }
}
}  // namespace

std::vector<std::string> validate_scenario(const std::string& path) {
  std::vector<std::string> messages;
  try {
    std::ifstream in(path, std::ios::binary);
    std::error_code ec;
    if (!in) {
      throw InputError(path, "", "", fs::exists(path, ec) ? "cannot read the scenario file" : "no such scenario file");
    }
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::vector<InputError> form;
    const Scenario s = parse_scenario(text, path, form);
    for (const InputError& e : form) messages.push_back(e.what());
    yaml::Problems files;
    check_referenced_files(s, form, files);
    for (const InputError& e : files.errors()) messages.push_back(e.what());
  } catch (const InputError& e) {
    messages.push_back(e.what());
  } catch (const std::exception& e) {
    messages.push_back(path + ": " + e.what());
  }
  return messages;
}

std::vector<std::string> find_scenario_files(const std::vector<std::string>& paths, std::vector<std::string>* missing) {
  std::vector<std::string> files;
  for (const std::string& p : paths) {
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      std::vector<std::string> found;
      for (auto it = fs::recursive_directory_iterator(p, ec); !ec && it != fs::recursive_directory_iterator();
           it.increment(ec)) {
        const std::string ext = it->path().extension().string();
        if (it->is_regular_file() && (ext == ".yaml" || ext == ".yml")) found.push_back(it->path().string());
      }
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else if (fs::exists(p, ec)) {
      files.push_back(p);
    } else if (missing) {
      missing->push_back(p);
    }
  }
  return files;
}

}  // namespace walkmate
