// Follow mode in closed loop: Pepper's three sparse lasers ray-cast a walking crutch user's legs,
// the Follower detects, tracks and designates them and commands u_h, and a base with the
// trial's acceleration limits executes it. Plus the follow law's guarantees on their own.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "follow/scan_sim.hpp"
#include "walkmate/core/error.hpp"
#include "walkmate/follow/follower.hpp"

namespace walkmate {
namespace {

// A walk as timed waypoints, linear in between; held at the ends.
struct Walk {
  std::vector<std::pair<double, Vec2>> points;
  Vec2 at(double t) const {
    if (t <= points.front().first) return points.front().second;
    for (std::size_t i = 1; i < points.size(); ++i) {
      if (t <= points[i].first) {
        const double a = (t - points[i - 1].first) / (points[i].first - points[i - 1].first);
        return points[i - 1].second + (points[i].second - points[i - 1].second) * a;
      }
    }
    return points.back().second;
  }
  Vec2 velocity(double t) const { return (at(t + 0.01) - at(t - 0.01)) / 0.02; }
};

struct Loop {
  SensorLayout layout = pepper_sensor_layout();
  Follower follower;
  test::Base base;
  SensorFrame frame;
  Stamped<PersonObservation> no_person;
  std::mt19937 rng{11};
  double next_scan = 0.0;
  Twist2 u;
  Status status = Status::not_configured;
  bool bodies = false;  // people as the scenario simulator draws them: 0.25 m radius circles

  Loop() { follower.configure(layout, FollowerConfig{}); }
  // One 50 Hz cycle; the lasers refresh at 6.66 Hz.
  void step(double t, const std::vector<const Walk*>& people) {
    if (t >= next_scan) {
      test::Scene scene;
      for (const Walk* w : people) {
        if (bodies) {
          scene.circles.push_back({w->at(t), 0.25});
        } else {
          test::add_legs(scene, w->at(t), w->velocity(t), t);
        }
      }
      test::fill_frame(frame, layout, base.pose, scene, t, &rng, 0.015);
      next_scan += 0.15;
    }
    status = follower.step(t, base.pose, frame, no_person, u);
    base.step(u, 0.02);
  }
};

void follow_crutch_user(bool bodies) {
  Loop loop;
  loop.bodies = bodies;
  // The person starts behind-right of the robot (seen by the right laser), walks 3 m at
  // 0.3 m/s (a crutch user; the robot's own limit is the trial's 0.35 m/s), stands 6 s, then
  // walks on, turning 30 degrees to the left.
  const Vec2 s{-0.42, -0.91};
  const Vec2 turn = rotate({1.0, 0.0}, kPi / 6.0);
  const Walk person{{{0.0, s}, {1.0, s}, {11.0, s + Vec2{3.0, 0.0}}, {17.0, s + Vec2{3.0, 0.0}},
                     {27.0, s + Vec2{3.0, 0.0} + turn * 3.0}}};
  const std::vector<const Walk*> people{&person};
  int id = 0, walking = 0, in_band = 0, waiting = 0, standing = 0, tracking = 0, cycles = 0, off_path = 0;
  double min_d = 1e9, max_speed_standing = 0.0;
  for (int k = 0; k <= 27 * 50; ++k) {
    const double t = 0.02 * k;
    loop.step(t, people);
    if (id == 0 && t >= 0.6) {
      id = loop.follower.designate_nearest_behind(loop.base.pose, t);
      ASSERT_NE(id, 0) << "nobody behind the robot at t = " << t;
    }
    if (id == 0) continue;
    ++cycles;
    const Vec2 p = person.at(t);
    // Footprint to the person's centre, as the law and the benchmark measure it.
    const double d = loop.follower.law().footprint_distance(loop.base.pose, p);
    min_d = std::min(min_d, d);
    tracking += loop.follower.target().state() == TargetState::tracking ? 1 : 0;
    EXPECT_TRUE(loop.follower.target().track_id() == id || loop.follower.target().state() != TargetState::tracking);
    const bool moving = norm(person.velocity(t)) > 0.1;
    const bool settled_walk = (t > 4.0 && t < 11.0) || (t > 20.0 && t < 27.0);
    if (moving && settled_walk) {
      ++walking;
      in_band += (d >= 0.7 && d <= 1.5) ? 1 : 0;
      // Off the person's walking line, on the left (the crutch is in the right hand).
      const Vec2 h = normalized(person.velocity(t));
      off_path += cross(h, loop.base.pose.position() - p) > 0.3 ? 1 : 0;
    }
    if (t > 13.0 && t < 17.0) {
      ++standing;
      waiting += loop.status == Status::waiting_for_person ? 1 : 0;
      max_speed_standing = std::max(max_speed_standing, loop.base.v.speed());
    }
  }
  const double band_fraction = static_cast<double>(in_band) / walking;
  std::cout << "follow: in band " << band_fraction << ", min distance " << min_d << " m, tracking "
            << static_cast<double>(tracking) / cycles << ", off path " << static_cast<double>(off_path) / walking << "\n";
  EXPECT_GT(min_d, 0.5);
  EXPECT_GT(band_fraction, 0.9);
  EXPECT_GT(static_cast<double>(off_path) / walking, 0.9);
  EXPECT_GT(static_cast<double>(tracking) / cycles, 0.95);
  EXPECT_EQ(waiting, standing);
  EXPECT_LT(max_speed_standing, 0.05);
  // It went along: at the end it is near the person, ahead of them.
  const Vec2 end = person.at(27.0);
  EXPECT_LT(norm(loop.base.pose.position() - end), 1.5);
  EXPECT_GT(dot(loop.base.pose.position() - end, turn), 0.0);
}

TEST(Follower, FollowsACrutchUserAheadToTheFreeSideAndWaitsWhenTheyStop) { follow_crutch_user(false); }
// The same walk with the person drawn as the scenario simulator does (a body circle, seen as a
// blob), so that follow mode behaves the same in the benchmark scenarios.
TEST(Follower, FollowsASimulatedBodyTheSameWay) { follow_crutch_user(true); }

TEST(Follower, GoesAlongAtOnceWhenASlowWalkerSetsOffAfterARest) {
  // A crutch user at 0.2 m/s (the slow end of the suite's walks) stands beside the robot, then
  // sets off. They count as walking within a second, and the robot goes along instead of
  // holding still inside the band while they walk up to it.
  Loop loop;
  const Vec2 s{-0.42, -0.91};
  const Walk person{{{0.0, s}, {6.0, s}, {21.0, s + Vec2{3.0, 0.0}}}};
  const std::vector<const Walk*> people{&person};
  int id = 0, walking = 0, in_band = 0;
  double set_off = -1.0, min_d = 1e9;
  for (int k = 0; k <= 21 * 50; ++k) {
    const double t = 0.02 * k;
    loop.step(t, people);
    if (id == 0 && t >= 0.6) id = loop.follower.designate_nearest_behind(loop.base.pose, t);
    if (id == 0 || t < 6.0) continue;
    if (set_off < 0.0 && loop.follower.law().diagnostics().person_walking) set_off = t;
    const double d = loop.follower.law().footprint_distance(loop.base.pose, person.at(t));
    min_d = std::min(min_d, d);
    if (t > 8.0) {
      ++walking;
      in_band += (d >= 0.7 && d <= 1.5) ? 1 : 0;
    }
  }
  ASSERT_NE(id, 0);
  std::cout << "slow walker: walking after " << set_off - 6.0 << " s, in band " << static_cast<double>(in_band) / walking
            << ", min distance " << min_d << " m\n";
  ASSERT_GT(set_off, 0.0) << "a 0.2 m/s walk was never taken as walking";
  EXPECT_LT(set_off - 6.0, 1.0);
  EXPECT_GT(min_d, 0.6);
  EXPECT_GT(static_cast<double>(in_band) / walking, 0.95);
}

TEST(Follower, LostPersonStopTurnTowardLastSeenIgnoreStrangerReacquire) {
  Loop loop;
  const Vec2 s{-0.42, -0.91};
  // Walks 2.4 m, then is gone at t = 7 (behind a door); comes back at t = 16, standing a little
  // further on. A stranger turns up at t = 12 in front of the robot, off the gate.
  Walk person{{{0.0, s}, {1.0, s}, {7.0, s + Vec2{2.4, 0.0}}}};
  const Vec2 back = s + Vec2{2.7, 0.0};
  const Walk returned{{{0.0, back}}};
  int id = 0;
  Vec2 last_seen, stranger_at;
  const Walk* stranger = nullptr;
  Walk stranger_walk;
  double speed_at_11 = 1.0, bearing_error_at_15 = 1.0;
  Vec2 predicted_at_15;
  Status status_at_9 = Status::ok, status_at_15 = Status::ok;
  for (int k = 0; k <= 20 * 50; ++k) {
    const double t = 0.02 * k;
    std::vector<const Walk*> people;
    if (t < 7.0) people.push_back(&person);
    if (t >= 16.0) people.push_back(&returned);
    if (k == 12 * 50) {
      // 2.8 m ahead of the robot, 25 degrees off its heading: seen by the front laser.
      stranger_at = loop.base.pose.transform(rotate({2.8, 0.0}, 25.0 * kPi / 180.0));
      stranger_walk = Walk{{{0.0, stranger_at}}};
      stranger = &stranger_walk;
      EXPECT_GT(norm(stranger_at - last_seen), 1.5);
    }
    if (stranger != nullptr) people.push_back(stranger);
    loop.step(t, people);
    if (id == 0 && t >= 0.6) id = loop.follower.designate_nearest_behind(loop.base.pose, t);
    if (t < 7.0) last_seen = person.at(t);
    if (k == 9 * 50) status_at_9 = loop.status;
    if (k == 11 * 50) speed_at_11 = loop.base.v.speed();
    if (k == 15 * 50) {
      status_at_15 = loop.status;
      // Where the person should be: the last seen position carried on at their pace.
      predicted_at_15 = loop.follower.target().predicted_position(t);
      const Vec2 to = predicted_at_15 - loop.base.pose.position();
      bearing_error_at_15 = std::fabs(wrap_angle(std::atan2(to.y, to.x) - loop.base.pose.yaw));
    }
    if (t > 12.5 && t < 16.0) {
      // The stranger is tracked, but never becomes the followed person.
      const TargetState st = loop.follower.target().state();
      EXPECT_EQ(st, TargetState::lost) << "t = " << t;
      EXPECT_EQ(loop.status, Status::searching_person) << "t = " << t;
    }
  }
  ASSERT_NE(id, 0);
  EXPECT_EQ(status_at_9, Status::searching_person);
  EXPECT_LT(speed_at_11, 0.01);          // slowed down and stopped
  EXPECT_EQ(status_at_15, Status::searching_person);
  EXPECT_LT(bearing_error_at_15, 0.15);  // and turned to face where the person should be by now,
  EXPECT_LT(norm(predicted_at_15 - back), 0.3);  // which is where they turn up again
  // Found again where it was expected: followed (standing: waiting), not searching.
  EXPECT_EQ(loop.follower.target().state(), TargetState::tracking);
  EXPECT_NE(loop.status, Status::searching_person);
  const PersonTrack* t = loop.follower.tracker().find(loop.follower.target().track_id());
  ASSERT_NE(t, nullptr);
  EXPECT_LT(norm(t->position - back), 0.3);
  EXPECT_GT(norm(t->position - stranger_at), 1.0);
}

TEST(Follower, LooksBehindForAPersonStandingInTheBlindRearAndFollows) {
  // The scenario default: the person (a 0.25 m body) stands 1 m straight behind the robot's
  // start, inside Pepper's rear blind wedge. look_behind() turns the robot until a side laser
  // sees them, designates them, and following starts.
  Loop loop;
  loop.bodies = true;
  const Vec2 s{-1.0, 0.0};
  const Walk person{{{0.0, s}, {4.0, s}, {14.0, s + Vec2{3.0, 0.0}}}};
  const std::vector<const Walk*> people{&person};
  loop.follower.look_behind(loop.base.pose);
  double designated_at = -1.0;
  int walking = 0, in_band = 0;
  for (int k = 0; k <= 14 * 50; ++k) {
    const double t = 0.02 * k;
    loop.step(t, people);
    if (designated_at < 0.0) {
      if (!loop.follower.looking_behind()) {
        designated_at = t;
      } else {
        EXPECT_EQ(loop.status, Status::searching_person);
        EXPECT_LT(loop.base.v.speed(), 1e-9);  // it only turns
      }
    }
    if (t > 8.0 && norm(person.velocity(t)) > 0.1) {
      ++walking;
      const double d = loop.follower.law().footprint_distance(loop.base.pose, person.at(t));
      in_band += (d >= 0.7 && d <= 1.5) ? 1 : 0;
    }
  }
  ASSERT_GT(designated_at, 0.0);
  EXPECT_LT(designated_at, 3.0);
  EXPECT_EQ(loop.follower.target().state(), TargetState::tracking);
  EXPECT_LT(norm(loop.follower.target().estimate().position - person.at(14.0)), 0.25);
  EXPECT_GT(static_cast<double>(in_band) / walking, 0.9);
  // The followed person's track is the tracker's steady one (PersonTrackerConfig).
  EXPECT_EQ(loop.follower.tracker().steady_track(), loop.follower.target().track_id());
}

// A tracker, a followed person and the follow law, with the defaults.
struct LawAndTarget {
  PersonTracker tracker;
  FollowedPerson target;
  FollowTarget law;
  LawAndTarget() {
    tracker.configure(PersonTrackerConfig{});
    target.configure(FollowedPersonConfig{});
    law.configure(FollowConfig{});
  }
};

TEST(FollowTarget, NeverMovesTowardThePersonInsideTheBand) {
  LawAndTarget s;
  PersonTracker& tracker = s.tracker;
  FollowedPerson& target = s.target;
  FollowTarget& law = s.law;
  // The person at many places within the band's inner edge (0.7 m), walking in many directions,
  // some of them straight at the robot: the command never has a component toward them.
  int checked = 0;
  for (int a = 0; a < 12; ++a) {
    for (int h = 0; h < 8; ++h) {
      for (double d : {0.2, 0.35, 0.49, 0.6, 0.69}) {
        tracker.reset();
        const Pose2 robot{0.5, -0.3, 0.4};
        const Vec2 p = robot.position() + rotate({d, 0.0}, a * kPi / 6.0);
        PersonCandidate z;
        z.kind = CandidateKind::leg_pair;
        z.position = p;
        const int id = tracker.add_confirmed(0.0, z);
        ASSERT_TRUE(target.designate(tracker, id, 0.0));
        // Give the track a walking velocity with two more measurements.
        const Vec2 v = rotate({0.5, 0.0}, h * kPi / 4.0);
        for (int k = 1; k <= 6; ++k) {
          z.position = p + v * (0.1 * k);
          ASSERT_TRUE(tracker.update_track(id, 0.1 * k, z));
        }
        // The robot sits where the person is now, minus the offset: d away from the estimate.
        const PersonTrack* tr = tracker.find(id);
        const Pose2 at{tr->position.x - (p.x - robot.x), tr->position.y - (p.y - robot.y), robot.yaw};
        ASSERT_EQ(target.update(tracker, 0.6), TargetState::tracking);
        Twist2 u;
        law.reset(at);
        const Status st = law.compute(0.6, at, target, u);
        EXPECT_TRUE(st == Status::ok || st == Status::waiting_for_person);
        const Vec2 u_map = at.rotate_vector(u.linear());
        const Vec2 to_person = target.estimate().position - at.position();
        EXPECT_LE(dot(u_map, normalized(to_person)), 1e-9) << "d " << d << " a " << a << " h " << h;
        EXPECT_LE(u.speed(), law.limits().max_speed + 1e-12);
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 12 * 8 * 5);
}

TEST(FollowTarget, TheProxemicLimitIsTheRuleAsAHalfPlane) {
  // The half-plane the blend holds (proxemic_limit): toward the person's estimate, at most 0
  // inside the edge, then the speed the base brakes from (at max_accel) over the distance
  // beyond it, up to max speed. The edge is the band's inner one while nobody else is near,
  // the proxemic minimum with passers-by near (room for the blend to slide aside for them).
  LawAndTarget s;
  PersonTracker& tracker = s.tracker;
  FollowedPerson& target = s.target;
  FollowTarget& law = s.law;
  law.set_geometry(Footprint{}, nullptr);
  Vec2 toward;
  double allowed = -1.0;
  EXPECT_FALSE(law.proxemic_limit(Pose2{}, target, toward, allowed));  // nobody designated
  PersonCandidate z;
  z.kind = CandidateKind::leg_pair;
  z.position = {0.0, 2.0};
  ASSERT_TRUE(target.designate(tracker, tracker.add_confirmed(0.0, z), 0.0));
  const FollowConfig& c = law.config();
  const MotionLimits& lim = law.limits();
  const double braking_room = lim.max_speed * lim.max_speed / (2.0 * lim.max_accel);  // 0.2 m
  EXPECT_FALSE(law.passers_by_near());  // alone with the person until told otherwise
  for (const bool near : {false, true}) {
    law.set_passers_by_near(near);
    const double edge = near ? c.proxemic_min_m : c.band_min_m;
    int inside = 0, ramp = 0, beyond = 0;
    for (double y = 0.5; y <= 2.0; y += 0.05) {
      const Pose2 robot{0.0, 2.0 - y, 0.3};
      ASSERT_TRUE(law.proxemic_limit(robot, target, toward, allowed));
      EXPECT_NEAR(toward.x, 0.0, 1e-9);
      EXPECT_NEAR(toward.y, 1.0, 1e-9);
      const double d = law.footprint_distance(robot, z.position);
      if (d <= edge) {
        EXPECT_EQ(allowed, 0.0) << "d " << d << " near " << near;
        ++inside;
      } else if (d >= edge + braking_room) {
        EXPECT_NEAR(allowed, lim.max_speed, 1e-6);
        ++beyond;
      } else {
        // Braking at max_accel from `allowed` stops the base within d - edge.
        EXPECT_NEAR(allowed * allowed / (2.0 * lim.max_accel), d - edge, 1e-6);
        ++ramp;
      }
    }
    EXPECT_GT(inside, 0);
    EXPECT_GT(ramp, 0);
    EXPECT_GT(beyond, 0);
  }
}

TEST(FollowTarget, ConfigurationIsChecked) {
  EXPECT_EQ(check(FollowConfig{}), "");
  EXPECT_EQ(check(FollowerConfig{}), "");
  FollowConfig c;
  c.ahead_m = 0.9;
  c.lateral_m = 0.1;  // in the person's path
  EXPECT_NE(check(c).find("follow.lateral"), std::string::npos);
  c = FollowConfig{};
  c.ahead_m = 2.0;  // the place outside the band
  EXPECT_NE(check(c).find("follow.ahead"), std::string::npos);
  c = FollowConfig{};
  c.band_min_m = 0.4;  // inside the proxemic minimum
  EXPECT_NE(check(c).find("follow.band_min"), std::string::npos);
  FollowTarget law;
  EXPECT_THROW(law.configure(c), InputError);
  FollowerConfig f;
  f.laser_timeout_s = 0.0;
  EXPECT_NE(check(f).find("follow.laser_timeout"), std::string::npos);
  Follower follower;
  Twist2 u{1.0, 1.0, 1.0};
  EXPECT_EQ(follower.step(0.0, Pose2{}, SensorFrame{}, Stamped<PersonObservation>{}, u), Status::not_configured);
  EXPECT_TRUE(u.is_zero());
  follower.configure(pepper_sensor_layout(), FollowerConfig{});
  EXPECT_EQ(follower.step(0.0, Pose2{0.0, std::nan(""), 0.0}, SensorFrame{}, Stamped<PersonObservation>{}, u),
            Status::input_invalid_odometry);
  // Nobody designated: searching, holding still.
  EXPECT_EQ(follower.step(0.1, Pose2{}, SensorFrame{}, Stamped<PersonObservation>{}, u), Status::searching_person);
  EXPECT_TRUE(u.is_zero());
}

TEST(Follower, ExternalObservationDesignatesAndFeedsTheTarget) {
  Follower follower;
  follower.configure(pepper_sensor_layout(), FollowerConfig{});
  SensorFrame empty;
  // A camera tracker sees the person behind the robot, where the lasers are blind (rear wedge).
  Stamped<PersonObservation> cam = stamped(0.0, PersonObservation{{-1.0, 0.0}, {0.0, 0.0}, 0.9});
  const int id = follower.designate_observed(cam);
  ASSERT_NE(id, 0);
  Twist2 u;
  Status st = Status::ok;
  // The person walks forward at 0.4 m/s past the robot's right; only the camera sees them.
  for (int k = 1; k <= 100; ++k) {
    const double t = 0.02 * k;
    cam = stamped(t, PersonObservation{{-1.0 + 0.4 * t, -0.6}, {0.4, 0.0}, 0.9});
    st = follower.step(t, Pose2{}, empty, cam, u);
  }
  EXPECT_EQ(follower.target().track_id(), id);
  EXPECT_EQ(follower.target().state(), TargetState::tracking);
  EXPECT_EQ(st, Status::ok);
  EXPECT_NEAR(follower.target().estimate().position.x, -1.0 + 0.4 * 2.0, 0.1);
  EXPECT_NEAR(follower.target().estimate().velocity.x, 0.4, 0.1);
  EXPECT_GT(u.vx, 0.0);  // going along at the person's pace
  // A jump to somewhere else is not this person: ignored, and the target coasts then is lost.
  for (int k = 101; k <= 200; ++k) {
    const double t = 0.02 * k;
    cam = stamped(t, PersonObservation{{4.0, 3.0}, {0.0, 0.0}, 0.9});
    st = follower.step(t, Pose2{}, empty, cam, u);
  }
  EXPECT_EQ(follower.target().state(), TargetState::lost);
  EXPECT_EQ(st, Status::searching_person);
}

}  // namespace
}  // namespace walkmate
