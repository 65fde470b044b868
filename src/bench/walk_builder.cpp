#include "bench/walk_builder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>

#include "bench/obstacle_placer.hpp"
#include "bench/people_placer.hpp"
#include "bench/route_sampler.hpp"

namespace walkmate::bench {

namespace {

const UserProfile kPushingProfiles[] = {UserProfile::steady, UserProfile::fatigue, UserProfile::tremor,
                                        UserProfile::hemiplegic, UserProfile::heavy_leaner};
const ContactPoint kContacts[] = {ContactPoint::back, ContactPoint::front_shoulders, ContactPoint::neck};
const FaultSpec::Kind kFaultKinds[] = {FaultSpec::Kind::dropout, FaultSpec::Kind::stale, FaultSpec::Kind::noise,
                                       FaultSpec::Kind::ghost, FaultSpec::Kind::freeze};

__attribute__((format(printf, 1, 2))) std::string fmt(const char* format, ...) {
  char buf[200];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buf, sizeof buf, format, args);
  va_end(args);
  return buf;
}

Vec2 behind_start(const SampledRoute& r, double distance) {
  const double h = r.start_heading();
  return r.start - Vec2{std::cos(h), std::sin(h)} * distance;
}

// A route whose start leaves room for the person `behind` metres back along its first leg.
std::optional<SampledRoute> route_with_room_behind(const MapSpace& space, GeneratorRng& rng, const RouteLimits& limits,
                                                   double behind, double clearance) {
  for (int k = 0; k < 10; ++k) {
    std::optional<SampledRoute> r = sample_route(space, rng, limits);
    if (!r) return std::nullopt;
    const Vec2 p = behind_start(*r, behind);
    if (space.clearance(p) >= clearance && space.segment_clear(p, r->start, 0.3)) return r;
  }
  return std::nullopt;
}

std::string route_note(const SampledRoute& r) {
  return fmt("route: %zu legs, %.1f m through the building's free space", r.points.size(), r.length());
}

// A pushed walk (assisted): the user at their contact, the base facing the first leg (its back
// leading for front_shoulders), the person standing where the profile's body would.
std::optional<BuiltWalk> pushed_walk(MapSpace& space, GeneratorRng& rng, std::size_t ordinal) {
  // The person stands about 0.55 m behind the base, on the route's line.
  const std::optional<SampledRoute> route = route_with_room_behind(space, rng, RouteLimits{}, 0.55, 0.25);
  if (!route) return std::nullopt;
  BuiltWalk w;
  Scenario& s = w.scenario;
  s.mode = ControlMode::assisted;
  s.user.profile = kPushingProfiles[ordinal % 5];
  s.user.contact = kContacts[(ordinal / 5) % 3];
  s.user.force_scale = rng.uniform(0.5, 2.0);
  s.user.speed = rng.uniform(0.2, 0.35);
  const double heading = route->start_heading();
  const double yaw = s.user.contact == ContactPoint::front_shoulders ? wrap_angle(heading + kPi) : heading;
  s.start = Pose2{route->start.x, route->start.y, yaw};
  s.route = route->points;
  s.duration = route->length() / *s.user.speed * 1.6 + 30.0;
  s.expect.collisions = 0;
  w.comment.push_back(route_note(*route));
  w.comment.push_back(std::string("user: ") + to_string(s.user.profile) + ", pushes at " + to_string(s.user.contact) +
                      fmt(", %.2f m/s, force x %.2f", *s.user.speed, s.user.force_scale) +
                      (s.user.contact == ContactPoint::front_shoulders ? " (base reversed: start yaw = heading + pi)" : ""));
  return w;
}

std::optional<SampledRoute> route_of(const Scenario& s) {
  SampledRoute r;
  r.start = s.start.position();
  r.points = s.route;
  return r;
}

std::optional<BuiltWalk> pushed_obstacles(MapSpace& space, GeneratorRng& rng, std::size_t ordinal) {
  std::optional<BuiltWalk> w = pushed_walk(space, rng, ordinal);
  if (!w) return std::nullopt;
  const bool block = ordinal % 8 == 7;
  const std::optional<PlacedObstacles> placed =
      place_obstacles(space, rng, *route_of(w->scenario), 1 + static_cast<int>(rng.index(3)), block);
  if (!placed) return std::nullopt;
  w->scenario.obstacles = placed->obstacles;
  for (const std::string& n : placed->notes) w->comment.push_back("unmapped " + n);
  if (placed->blocked) {
    w->comment.push_back("no way round for Pepper's shell within 1.5 x the route (grid search on the inflated map):");
    w->comment.push_back("the robot must stop safely, without a collision");
  } else {
    w->comment.push_back("each obstacle leaves a way round for the shell (grid search on the inflated map)");
  }
  return w;
}

// Adds 1-3 passers-by (the first one's role cycles with ordinal) and lengthens the walk for
// those who stand in the way.
bool add_people(MapSpace& space, GeneratorRng& rng, BuiltWalk& w, std::size_t ordinal, int count, bool close) {
  const PersonRole roles[] = {PersonRole::oncoming, PersonRole::crossing, PersonRole::standing};
  const std::optional<SampledRoute> route = route_of(w.scenario);
  const double speed = w.scenario.user.speed.value_or(0.25);
  for (int k = 0; k < count; ++k) {
    const PersonRole role = k == 0 ? roles[ordinal % 3] : roles[rng.index(3)];
    const std::optional<PlacedPerson> p = place_person(space, rng, *route, role, speed, close && k == 0);
    if (!p) {
      if (k == 0) return false;
      continue;
    }
    w.scenario.obstacles.push_back(p->obstacle);
    w.comment.push_back(p->note);
    w.scenario.duration = std::max(w.scenario.duration, p->obstacle.waypoints.back().t + 40.0);
  }
  return true;
}

std::optional<BuiltWalk> pushed_people(MapSpace& space, GeneratorRng& rng, std::size_t ordinal) {
  std::optional<BuiltWalk> w = pushed_walk(space, rng, ordinal);
  if (!w || !add_people(space, rng, *w, ordinal, 1 + static_cast<int>(rng.index(3)), false)) return std::nullopt;
  return w;
}

// Follow mode along a route: a crutch user 1 m behind the robot, at 0.19-0.25 m/s with the
// profile's rests. Variants: the route as sampled, out and back (the person turns back toward
// the robot), and with a pedestrian passing close by.
std::optional<BuiltWalk> follow_route(MapSpace& space, GeneratorRng& rng, std::size_t ordinal) {
  const std::size_t variant = ordinal % 3;
  RouteLimits limits;
  if (variant == 1) {  // one leg out; the way back doubles it
    limits.min_legs = 1;
    limits.max_legs = 1;
    limits.min_length = 4.0;
    limits.max_length = 14.0;
  }
  // The person starts 1 m behind the robot (the format's default).
  std::optional<SampledRoute> route = route_with_room_behind(space, rng, limits, 1.0, 0.35);
  if (!route) return std::nullopt;
  if (variant == 1) {
    // Out along the first leg, then back past the start.
    route->points = {route->points.front(), route->start + normalized(route->points.front() - route->start) * 0.5};
  }
  const double heading = route->start_heading();
  BuiltWalk w;
  Scenario& s = w.scenario;
  s.mode = ControlMode::follow;
  s.user.profile = UserProfile::crutch;
  s.user.speed = rng.uniform(0.19, 0.25);
  s.start = Pose2{route->start.x, route->start.y, heading};
  s.route = route->points;
  s.duration = route->length() / *s.user.speed * 1.5 + 40.0;
  s.expect.collisions = 0;
  w.comment.push_back(route_note(*route));
  w.comment.push_back(fmt("follow mode: a crutch user walks the route at %.2f m/s (with the profile's rests), starting 1 m behind the robot",
                          *s.user.speed));
  if (variant == 1) w.comment.push_back("the person walks out and turns back toward the robot");
  if (variant == 2 && !add_people(space, rng, w, 0, 1, true)) return std::nullopt;
  return w;
}

std::optional<BuiltWalk> follow_track(WalkContext& context, GeneratorRng& rng, std::size_t ordinal) {
  if (!context.tracks) return std::nullopt;
  const WalkVariant variants[] = {WalkVariant::any, WalkVariant::stops, WalkVariant::turns_back,
                                  WalkVariant::passes_close};
  const double speed = rng.uniform(0.19, 0.25);
  WalkVariant variant = variants[ordinal % 4];
  std::optional<PlacedTrack> placed = place_track(context.space, rng, *context.tracks, variant, speed);
  if (!placed && variant != WalkVariant::any) placed = place_track(context.space, rng, *context.tracks, WalkVariant::any, speed);
  if (!placed) return std::nullopt;
  BuiltWalk w;
  Scenario& s = w.scenario;
  s.mode = ControlMode::follow;
  s.start = placed->robot_start;
  s.user.profile = UserProfile::crutch;
  s.user.track = placed->track;
  s.user.track->file = context.tracks_ref + "/" + placed->track.file;
  if (placed->crowd) {
    s.crowd = placed->crowd;
    s.crowd->file = s.user.track->file;
  }
  s.duration = placed->walk_time_s + 30.0;
  s.expect.collisions = 0;
  w.comment.push_back("follow mode: " + placed->note);
  w.comment.push_back("placed into the map's free space (rotated and shifted): every sample keeps 0.5 m from the walls,");
  w.comment.push_back("the crowd is the scene's people within 3 m of the person, less those who would walk through walls here");
  return w;
}

// 1-2 sensor faults at random times on a pushed or a follow walk.
std::optional<BuiltWalk> faults(WalkContext& context, GeneratorRng& rng, std::size_t ordinal) {
  const bool follow = ordinal % 4 == 3;
  std::optional<BuiltWalk> w = follow ? follow_route(context.space, rng, ordinal / 4 * 3) : pushed_walk(context.space, rng, ordinal);
  if (!w) return std::nullopt;
  std::vector<std::string> sensors;
  for (const std::string& name : fault_sensor_names()) {
    // Faults of what the mode does not read would test nothing.
    if (follow ? (name == "joints" || name == "touch") : name == "person") continue;
    sensors.push_back(name);
  }
  const int count = 1 + static_cast<int>(rng.index(2));
  for (int k = 0; k < count; ++k) {
    FaultSpec f;
    // The first fault walks through every sensor, and through the kinds at a different pace.
    f.sensor = k == 0 ? sensors[ordinal % sensors.size()] : rng.pick(sensors);
    f.kind = k == 0 ? kFaultKinds[(ordinal + ordinal / sensors.size()) % 5] : kFaultKinds[rng.index(5)];
    f.from = rng.uniform(2.0, 0.5 * w->scenario.duration);
    f.to = std::min(w->scenario.duration, f.from + rng.uniform(3.0, 30.0));
    w->scenario.faults.push_back(f);
    static const char* const kNames[] = {"dropout", "stale", "noise", "ghost", "freeze"};
    w->comment.push_back("fault: " + f.sensor + " " + kNames[static_cast<int>(f.kind)] + fmt(" from %.1f s to %.1f s", f.from, f.to));
  }
  return w;
}

}  // namespace

std::optional<BuiltWalk> build_walk(const std::string& kind, WalkContext& context, GeneratorRng& rng,
                                    std::size_t ordinal) {
  std::optional<BuiltWalk> w;
  if (kind == "pushed_clear") w = pushed_walk(context.space, rng, ordinal);
  else if (kind == "pushed_obstacles") w = pushed_obstacles(context.space, rng, ordinal);
  else if (kind == "pushed_people") w = pushed_people(context.space, rng, ordinal);
  else if (kind == "follow_route") w = follow_route(context.space, rng, ordinal);
  else if (kind == "follow_track") w = follow_track(context, rng, ordinal);
  else if (kind == "faults") w = faults(context, rng, ordinal);
  if (w) w->scenario.seed = rng.next() % 1000000;
  return w;
}

}  // namespace walkmate::bench
