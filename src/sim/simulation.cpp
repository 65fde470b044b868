#include "walkmate/sim/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

#include "walkmate/core/error.hpp"
#include "walkmate/scenario/crowd.hpp"

namespace walkmate::sim {

std::uint64_t derive_seed(std::uint64_t scenario_seed, std::uint64_t component) noexcept {
  std::uint64_t z = scenario_seed + 0x9E3779B97F4A7C15ULL * (component + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

namespace {
OccupancyGrid load_world_map(const Scenario& s) {
  const std::string ext = std::filesystem::path(s.map_path).extension().string();
  if (ext != ".yaml" && ext != ".yml") {
    throw InputError(s.file, "map", s.map, "the simulator reads ROS map_server maps (.yaml) only");
  }
  return load_map_server(s.map_path);
}

std::optional<ReplayedTrack> load_track(const Scenario& s) {
  if (!s.user.track) return std::nullopt;
  const TrackSpec& ts = *s.user.track;
  const PedestrianTracks tracks = load_pedestrian_tracks(ts.path);
  const auto it = tracks.by_id.find(ts.id);
  if (it == tracks.by_id.end()) {
    throw InputError(s.file, "user.track.id", std::to_string(ts.id), "no pedestrian with this id in " + ts.file);
  }
  return ReplayedTrack(it->second, ts.frame_dt, ts.time_scale, ts.transform);
}

enum SeedComponent : std::uint64_t { kPerson = 1, kSensors, kBase, kBody, kJointNoise };
constexpr double kEpisodeClearance = 0.01;  // m
}  // namespace

Simulation::Simulation(const Scenario& scenario, SimConfig config)
    : scenario_(scenario), config_(std::move(config)), world_(load_world_map(scenario), scenario.obstacles),
      track_(load_track(scenario)) {
  if (scenario.crowd) {
    std::vector<ReplayedTrack> tracks;
    for (CrowdMember& m : load_crowd(scenario)) tracks.push_back(std::move(m.track));
    world_.set_crowd(std::move(tracks), scenario.crowd->radius);
  }
}

RunLog Simulation::run(Controller& controller) const {
  const Scenario& s = scenario_;
  const double dt = config_.dt;
  World world = world_;  // a fresh copy: runs do not share moving state
  const FaultSchedule faults(s.faults);
  SimPerson person(s, track_, derive_seed(s.seed, kPerson));
  SimSensors sensors(config_.layout, &faults, derive_seed(s.seed, kSensors), config_.sensor_noise);
  SimBase base(s.start, config_.base, derive_seed(s.seed, kBase));
  body::BodyModelConfig body_cfg = config_.body;
  body_cfg.seed = derive_seed(s.seed, kBody);
  body::BodyModel body(body_cfg);
  body.settle(1.0);
  std::mt19937_64 joint_rng(derive_seed(s.seed, kJointNoise));
  std::normal_distribution<double> normal(0.0, 1.0);

  controller.set_route(person.path());
  RunLog log;
  log.tremor_hz = person.tremor_hz();
  log.person_path = person.path();
  const bool follow = s.mode == ControlMode::follow;
  const std::size_t max_steps = static_cast<std::size_t>(std::ceil(s.duration / dt));
  log.steps.reserve(max_steps + 1);

  Polygon footprint_map, candidate_map;
  transform_polygon(config_.footprint, base.true_pose(), footprint_map);
  world.keep_crowd_off_start(footprint_map, config_.crowd_keep_away_m);
  TruthDistance truth = world.distance(footprint_map, follow);
  bool in_contact = false;
  std::optional<Vec2> contact_base;
  StepInput in;
  StepOutput out;
  Stamped<JointSignals> joints;
  Stamped<Pose2> odom_pose;
  Stamped<Twist2> odom_velocity;

  for (std::size_t k = 0; k <= max_steps; ++k) {
    const double t = static_cast<double>(k) * dt;
    world.set_time(t);
    const Pose2 pose = base.true_pose();
    const Vec2 vel_map = pose.rotate_vector(base.true_velocity().linear());
    // Nobody touches the robot until the controller's no-touch calibration is over.
    PersonState idle_person = person.state();
    idle_person.in_contact = false;
    idle_person.wanted_velocity = {};
    const PersonState& ps = t >= config_.person_start_s ? person.update(t, dt, pose, vel_map, footprint_map) : idle_person;
    if (follow) world.set_person(ps.position, config_.person_radius);
    // The recorded crowd's clock starts with the person's walk, so both move as recorded.
    if (t >= config_.person_start_s) world.step_crowd(dt, footprint_map, config_.crowd_keep_away_m);

    // The push reaches the controller only through the body's joint signals.
    if (ps.in_contact) {
      body.step(dt, ps.push);
    } else {
      body.step(dt);
    }
    JointSignals js = body.signals();
    const auto joint_fault = faults.active("joints", t);
    if (joint_fault == FaultSpec::Kind::noise || joint_fault == FaultSpec::Kind::ghost) {
      for (JointState& j : js.joints) {
        j.sensed += 0.02 * normal(joint_rng);
        j.current = std::fabs(j.current + 0.5 * normal(joint_rng));
      }
    }
    publish(joints, t, js, joint_fault);

    sensors.update(t, world, pose, contact_base);
    const auto odom_fault = faults.active("odometry", t);
    Pose2 loc = base.localised_pose();
    Twist2 mv = base.measured_velocity();
    if (odom_fault == FaultSpec::Kind::noise || odom_fault == FaultSpec::Kind::ghost) {
      loc = {loc.x + 0.3 * normal(joint_rng), loc.y + 0.3 * normal(joint_rng), wrap_angle(loc.yaw + 0.1 * normal(joint_rng))};
    }
    publish(odom_pose, t, loc, odom_fault);
    publish(odom_velocity, t, mv, odom_fault);

    in.now = t;
    in.map_T_base = odom_pose;
    in.base_velocity = odom_velocity;
    in.sensors = sensors.frame();
    in.joints = joints;
    // Follow mode: the therapist designates the person at the start (an external observation
    // during the first person_start_s); afterwards the robot only has its own sensors.
    if (follow && t < config_.person_start_s && !faults.active("person", t)) {
      in.person = Stamped<PersonObservation>{t, {ps.position, {}, 1.0}};
    }
    const auto t0 = std::chrono::steady_clock::now();
    controller.step(in, out);
    const auto t1 = std::chrono::steady_clock::now();

    // The base executes the previous command (latency) and this one is queued.
    base.command(out.command);
    Twist2 v_new;
    Pose2 p_new;
    base.propose(dt, v_new, p_new);
    transform_polygon(config_.footprint, p_new, candidate_map);
    const TruthDistance cand = world.distance(candidate_map, follow);
    bool contact_now = false;
    if (cand.distance <= 0.0) {
      base.block(dt);
      contact_now = true;
      truth = cand;
      truth.distance = 0.0;
      contact_base = base.true_pose().inverse_transform(cand.nearest_point);
    } else {
      base.accept(dt, v_new, p_new);
      std::swap(footprint_map, candidate_map);
      truth = cand;
      contact_base.reset();
    }
    // One episode lasts until the footprint is clear of everything by a centimetre again: a
    // base held against an obstacle alternates between blocked and tiny free moves.
    if (contact_now && !in_contact) {
      ++log.collisions;
      log.collision_kinds.push_back(cand.kind);
    }
    if (contact_now) {
      in_contact = true;
    } else if (truth.distance > kEpisodeClearance) {
      in_contact = false;
    }

    StepRecord r;
    r.t = t;
    r.pose = base.true_pose();
    r.velocity = base.true_velocity();
    r.velocity_map = r.pose.rotate_vector(r.velocity.linear());
    r.person = ps.position;
    r.wanted_velocity = ps.wanted_velocity;
    r.push_force = ps.in_contact ? ps.push.force : Vec2{};
    r.command = out.command;
    r.intent = out.intent;
    r.push_estimate = out.push_force;
    r.status = out.status;
    r.active_constraint = out.active_constraint;
    r.corridor_valid = out.corridor_valid;
    r.corridor_suggestion = out.corridor_suggestion;
    r.corridor_carrot = out.corridor_carrot;
    r.obstacle_direction = out.obstacle_direction;
    r.compliance = out.compliance;
    r.clearance_estimate = out.clearance_m;
    r.clearance = truth.distance;
    r.nearest = truth.kind;
    r.contact = contact_now;
    if (follow) r.person_distance = point_polygon_distance(footprint_map, ps.position);
    for (const Vec2& q : world.moving_positions()) {
      r.passer_by_distance = std::min(r.passer_by_distance, point_polygon_distance(footprint_map, q));
    }
    for (const World::Disc& c : world.crowd_now()) {
      r.passer_by_distance = std::min(r.passer_by_distance, point_polygon_distance(footprint_map, c.centre));
    }
    r.person_estimate = out.followed_person;
    // The controller's own account when it gives one: the blend row plans inline (simulation
    // only), and that planning is the worker thread's job on the robot, not the step's.
    r.step_us = out.step_duration_s > 0.0 ? out.step_duration_s * 1e6 : std::chrono::duration<double, std::micro>(t1 - t0).count();
    r.knee_temperature = body.temperature(JointId::knee_pitch);
    log.steps.push_back(r);
    log.end_time = t + dt;

    if (!follow && norm(r.pose.position() - person.goal()) <= s.goal_tolerance) {
      log.reached_goal = true;
      log.person_finished = true;
      break;
    }
    if (follow && ps.finished) {
      log.person_finished = true;
      break;
    }
  }
  return log;
}

}  // namespace walkmate::sim
