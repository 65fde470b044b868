#pragma once
// One benchmark run: the world truth, the simulated person, Pepper's body (push -> joint
// signals), sensors and base, driving a Controller at 50 Hz through StepInput/StepOutput.
// Per cycle: obstacles move, the person acts, the body turns the push into joint signals (the
// only way the push reaches the controller), sensors sample, the controller steps (timed by the
// wall clock), and the base executes the previous cycle's command; a motion that would make the
// true footprint touch anything is blocked (the base stops dead) and counts as contact.
#include <cstdint>
#include <optional>
#include <vector>

#include "walkmate/body/body_model.hpp"
#include "walkmate/control/controller.hpp"
#include "walkmate/core/sensor_layout.hpp"
#include "walkmate/scenario/scenario.hpp"
#include "walkmate/sim/sim_base.hpp"
#include "walkmate/sim/sim_person.hpp"
#include "walkmate/sim/sim_sensors.hpp"
#include "walkmate/sim/world.hpp"

namespace walkmate::sim {

struct SimConfig {
  double dt = 0.02;                       ///< control period (s): 50 Hz like ALMotion
  SensorLayout layout = pepper_sensor_layout();
  BaseParams base;
  SensorNoise sensor_noise;
  body::BodyModelConfig body;
  Polygon footprint = pepper_shell_footprint();  ///< true footprint, base frame
  double person_radius = 0.25;            ///< follow mode: the person's body
  /// Follow band (m): the follow module's configured band (FollowConfig, 0.7-1.5 m). Follow
  /// distances are measured from the true footprint to the person's centre.
  double follow_band_min_m = 0.7;
  double follow_band_max_m = 1.5;
  double wants_to_move_mps = 0.02;        ///< the person "wants to move" above this speed
  double person_start_s = 1.5;            ///< the person touches the robot from this time on
                                          ///< (the intent estimator calibrates untouched first)
  /// Scenario crowd: recorded pedestrians walk round the robot at this distance from its true
  /// footprint (m) instead of through it: people pass a robot with some room, and a pedestrian
  /// waiting against the shell would wedge the robot in (World::step_crowd).
  double crowd_keep_away_m = 0.3;
};

/// Everything the benchmark reads about one cycle.
struct StepRecord {
  double t = 0.0;
  Pose2 pose;                   ///< true pose (map)
  Twist2 velocity;              ///< true base velocity (base frame)
  Vec2 velocity_map;            ///< true planar velocity (map frame)
  Vec2 person;                  ///< the person's position (map)
  Vec2 wanted_velocity;         ///< what the person wants (map)
  Vec2 push_force;              ///< the true push (base frame, N); 0 without contact
  Twist2 command;               ///< the controller's command
  Twist2 intent;                ///< the controller's estimate of the person's intent
  Vec2 push_estimate;           ///< the controller's estimate of push_force (base frame, N)
  Status status = Status::ok;
  ActiveConstraint active_constraint = ActiveConstraint::none;  ///< what shaped the command
  bool corridor_valid = false;  ///< the controller had a corridor this cycle
  Twist2 corridor_suggestion;   ///< the corridor's (or the safe push's) suggestion (base frame)
  Vec2 corridor_carrot;         ///< the corridor's carrot (map), (0,0) without a corridor
  Vec2 obstacle_direction;      ///< the controller's unit vector toward the nearest obstacle (base frame)
  double compliance = 1.0;      ///< R_c the controller used
  double clearance_estimate = 0.0;  ///< the controller's own clearance
  double clearance = 0.0;       ///< true clearance of the footprint (m)
  TruthKind nearest = TruthKind::none;
  bool contact = false;         ///< the footprint touches something this cycle
  double person_distance = 0.0; ///< follow: footprint to the person's body (m)
  /// Footprint to the nearest other person's centre (m): the moving discs (the format's
  /// pedestrians) and the scenario crowd; 1e9 when there is nobody.
  double passer_by_distance = 1e9;
  FollowedPersonOutput person_estimate;  ///< follow: the controller's estimate of the person
  double step_us = 0.0;         ///< wall-clock time of controller.step()
  double knee_temperature = 0.0;
};

struct RunLog {
  std::vector<StepRecord> steps;
  bool reached_goal = false;       ///< assisted: the robot came within goal_tolerance of the goal
  bool person_finished = false;    ///< the person finished its route or track
  double end_time = 0.0;           ///< when the run stopped (s)
  int collisions = 0;              ///< separate contact episodes
  std::vector<TruthKind> collision_kinds;  ///< what each episode touched
  double tremor_hz = 0.0;          ///< the tremor frequency drawn (tremor profile)
  std::vector<Vec2> person_path;   ///< the route or track the person walks
};

class Simulation {
 public:
  /// Loads the scenario's map (map_server YAML) and track. Throws InputError.
  explicit Simulation(const Scenario& scenario, SimConfig config = {});

  /// Runs until the goal (assisted), the end of the person's walk (follow) or the duration.
  RunLog run(Controller& controller) const;

  const Scenario& scenario() const noexcept { return scenario_; }
  /// The seed of later runs. Every random draw derives from it in run() (construction draws
  /// nothing), so one simulation runs a scenario over many seeds without reloading its files.
  void reseed(std::uint64_t seed) noexcept { scenario_.seed = seed; }
  const SimConfig& config() const noexcept { return config_; }
  const World& world() const noexcept { return world_; }
  /// The map the robot is given (the building without the scenario's obstacles).
  const OccupancyGrid& prior_map() const noexcept { return world_.grid(); }
  const std::optional<ReplayedTrack>& track() const noexcept { return track_; }

 private:
  Scenario scenario_;
  SimConfig config_;
  World world_;
  std::optional<ReplayedTrack> track_;
};

/// A seed for one component of a run, derived from the scenario's seed (SplitMix64), so every
/// random draw of a run derives from that seed and components do not share streams.
std::uint64_t derive_seed(std::uint64_t scenario_seed, std::uint64_t component) noexcept;

}  // namespace walkmate::sim
