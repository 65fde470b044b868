#pragma once
// The simulated person, one model per profile (docs/scenarios.md "What the simulated person
// does"). The person wants to walk its route straight from point to point at its speed,
// ignorant of obstacles that are not in the map.
//
// Assisted modes: the person walks behind the robot (in front of it with front_shoulders) and
// pushes the body toward where it wants the robot: its hands are a spring-damper between where
// it wants the robot to be and where the robot is,
//     F = k (x_want - x_robot) + c (v_want - v_robot),     |x_want - x_robot| <= leash,
// x_want advancing at the person's wanted velocity. The leash is why the person walks *with* the
// robot: it cannot walk through it, so when the robot stops the person stops behind it and just
// pushes harder (up to its maximum force). Profiles shape the push:
//   steady       10-20 N while walking, heading noise ~5 deg (Ornstein-Uhlenbeck);
//   fatigue      push and speed fade linearly to half over 10 minutes, with rests;
//   tremor       a 4-6 Hz oscillation of 30 % of the push along it, and freezing episodes of
//                1-3 s (the wanted velocity drops to zero);
//   hemiplegic   weaker (0.6x), the hands off to one side (lateral offset) and a lateral bias;
//   heavy_leaner leans its weight on the robot (a downward load) and pushes 2.5x harder;
//   crutch       no contact; slower; stops now and then (follow mode).
// Follow mode: the person walks its route (or replays its recorded track) on its own and is a
// 0.25 m disc in the world; it waits when its next step would run into the robot.
// Every random draw comes from the seed.
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "walkmate/body/body_model.hpp"
#include "walkmate/scenario/pedestrian_tracks.hpp"
#include "walkmate/scenario/scenario.hpp"
#include "walkmate/sim/polygon.hpp"

namespace walkmate::sim {

/// The numbers behind a profile (defaults per profile from profile_params()).
struct ProfileParams {
  double speed = 0.30;            ///< preferred walking speed (m/s)
  double stiffness = 50.0;        ///< k of the hands (N/m)
  double damping = 30.0;          ///< c of the hands (N s/m)
  double max_force = 22.0;        ///< the most the person pushes (N)
  double leash = 0.25;            ///< how far ahead of the robot the person wants it at most (m)
  double heading_noise = 5.0 * kPi / 180.0;  ///< std of the heading wander (rad)
  double fade = 0.0;              ///< fatigue: fraction of push and speed lost at fade_time
  double fade_time = 600.0;       ///< s
  double tremor_amplitude = 0.0;  ///< fraction of the push
  double tremor_min_hz = 4.0, tremor_max_hz = 6.0;
  double stop_every_min = 0.0, stop_every_max = 0.0;  ///< rests/freezes: interval between (s), 0 = never
  double stop_min = 0.0, stop_max = 0.0;              ///< their duration (s)
  double lateral_offset = 0.0;    ///< hemiplegic: hands off the midline (m)
  double lateral_bias = 0.0;      ///< hemiplegic: constant sideways push (N, base frame, + left)
  double lean_load = 0.0;         ///< heavy_leaner: downward load (N)
};
ProfileParams profile_params(UserProfile p);

/// What the person does in one cycle.
struct PersonState {
  Vec2 position;          ///< where the person is (map)
  Vec2 wanted_velocity;   ///< the planar velocity the person wants to walk at (map)
  bool in_contact = false;
  body::Push push;        ///< the push on the robot (base frame), when in contact
  bool stopped = false;   ///< resting / freezing / waiting
  bool finished = false;  ///< reached the end of its route or track
  double tremor_hz = 0.0;
};

class SimPerson {
 public:
  /// track: the replayed walk (follow mode), if the scenario gives one.
  SimPerson(const Scenario& s, std::optional<ReplayedTrack> track, std::uint64_t seed);

  /// Advances to time t (dt after the previous call). robot: true pose and map-frame velocity;
  /// footprint_map: the robot's true footprint (follow mode: the person does not walk into it).
  const PersonState& update(double t, double dt, const Pose2& robot, Vec2 robot_velocity_map,
                            const Polygon& footprint_map);

  const PersonState& state() const noexcept { return state_; }
  const ProfileParams& params() const noexcept { return p_; }
  bool follow() const noexcept { return follow_; }
  /// The route the person walks (map frame): the scenario's route, or the replayed track's.
  const std::vector<Vec2>& path() const noexcept { return route_; }
  /// The last point: the goal.
  Vec2 goal() const noexcept { return route_.empty() ? Vec2{} : route_.back(); }
  /// The tremor frequency drawn for this run (0 when not tremor).
  double tremor_hz() const noexcept { return tremor_hz_; }
  /// Where the person stands relative to the robot while in contact (base frame).
  static Vec2 contact_offset(ContactPoint c);

 private:
  double activity(double t) const noexcept;  // fatigue factor on speed and push
  bool stop_episode(double t, double dt);
  Vec2 route_direction(Vec2 from, double lookahead);
  void update_assisted(double t, double dt, const Pose2& robot, Vec2 robot_velocity_map, double speed, bool stopped);
  void update_follow(double t, double dt, const Polygon& footprint_map, double speed, bool stopped);

  ProfileParams p_;
  ContactPoint contact_;
  bool follow_;
  std::vector<Vec2> route_;
  std::optional<ReplayedTrack> track_;
  double goal_tolerance_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  PersonState state_{};
  // assisted
  Vec2 want_;                 // where the person wants the robot (map)
  std::size_t segment_ = 0;   // route segment the person is on
  double heading_noise_ = 0.0;
  // tremor / rests
  double tremor_hz_ = 0.0, tremor_phase_ = 0.0;
  double next_stop_ = 0.0, stop_until_ = -1.0;
  // follow
  Vec2 position_;
  double track_time_ = 0.0;
};

}  // namespace walkmate::sim
