// The follow law's geometry: distances measured from the footprint, the place checked in the
// prior map (beside the person, narrowed by a wall, leading where there is no room beside them),
// the heading that keeps the person in a side laser and the direction of travel in the front one,
// and leg candidates on mapped obstacles dropped before tracking.
#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <random>

#include "follow/scan_sim.hpp"
#include "walkmate/clearance/distance_field.hpp"
#include "walkmate/clearance/footprint.hpp"
#include "walkmate/follow/follower.hpp"
#include "walkmate/map/occupancy_grid.hpp"

namespace walkmate {
namespace {

// A free floor 20 x 10 m (5 cm cells, origin at (-10, -5)) with walls of occupied cells wherever
// wall(p) says so.
template <typename WallFn>
std::shared_ptr<const DistanceField> floor_with(WallFn wall) {
  const double res = 0.05;
  OccupancyGrid g(400, 200, res, Pose2{-10.0, -5.0, 0.0}, Cell::free);
  for (int r = 0; r < g.height(); ++r)
    for (int c = 0; c < g.width(); ++c)
      if (wall(g.cell_center(c, r))) g.set(c, r, Cell::occupied);
  auto field = std::make_shared<DistanceField>();
  field->build(g, true, 5.0);
  return field;
}

// A corridor along x, free for |y| < half_width.
std::shared_ptr<const DistanceField> corridor(double half_width) {
  return floor_with([half_width](Vec2 p) { return std::fabs(p.y) >= half_width; });
}

// The person tracked at p walking at velocity v (a few measurements give the track its velocity).
struct Walker {
  PersonTracker tracker;
  FollowedPerson target;
  Walker(Vec2 p, Vec2 v) {
    tracker.configure(PersonTrackerConfig{});
    target.configure(FollowedPersonConfig{});
    PersonCandidate z;
    z.kind = CandidateKind::leg_pair;
    z.position = p - v * 0.6;
    const int id = tracker.add_confirmed(0.0, z);
    EXPECT_TRUE(target.designate(tracker, id, 0.0));
    for (int k = 1; k <= 6; ++k) {
      z.position = p - v * 0.6 + v * (0.1 * k);
      EXPECT_TRUE(tracker.update_track(id, 0.1 * k, z));
    }
    EXPECT_EQ(target.update(tracker, 0.6), TargetState::tracking);
  }
};

// The place the law picks for a person at the origin walking along +x (crutch in the right hand:
// the free side is +y), the robot standing near the person's left.
FollowDiagnostics place_in(std::shared_ptr<const DistanceField> field, const FollowConfig& config = FollowConfig{}) {
  Walker w({0.0, 0.0}, {0.3, 0.0});
  FollowTarget law;
  law.configure(config);
  law.set_geometry(Footprint{}, std::move(field));
  const Pose2 robot{0.5, 0.5, 0.0};
  law.reset(robot);
  Twist2 u;
  EXPECT_EQ(law.compute(0.6, robot, w.target, u), Status::ok);
  return law.diagnostics();
}

TEST(FollowPlace, BesideThePersonInAWideHall) {
  const FollowConfig c;
  const FollowDiagnostics d = place_in(corridor(4.0));
  EXPECT_EQ(d.place_kind, FollowPlace::beside);
  EXPECT_NEAR(d.place.x, c.ahead_m, 0.02);  // the tracker's estimate is a few cm off the origin
  EXPECT_NEAR(d.place.y, c.lateral_m, 0.02);
  // With no map every place is usable: the same one.
  const FollowDiagnostics n = place_in(nullptr);
  EXPECT_EQ(n.place_kind, FollowPlace::beside);
  EXPECT_NEAR(norm(n.place - d.place), 0.0, 1e-9);
}

TEST(FollowPlace, NarrowsTowardThePersonBesideAWallAndKeepsItsDistance) {
  // A 2.6 m corridor with the person on its centre line: 1.0 m to the side does not leave
  // place_clearance (0.35 m) to the wall at 1.3 m, a narrower offset does.
  const FollowConfig c;
  const auto field = corridor(1.3);
  const FollowDiagnostics d = place_in(field);
  EXPECT_EQ(d.place_kind, FollowPlace::narrowed);
  EXPECT_GE(field->distance(d.place), c.place_clearance_m);
  EXPECT_LT(d.place.y, c.lateral_m);
  EXPECT_GE(d.place.y, c.min_lateral_m - 0.02);
  EXPECT_GT(d.place.x, c.ahead_m);  // further ahead instead ...
  EXPECT_NEAR(norm(d.place), std::hypot(c.ahead_m, c.lateral_m), 0.03);  // ... at the same distance
}

TEST(FollowPlace, LeadsOnThePersonsLineWhereThereIsNoRoomBesideThem) {
  // A 1.4 m corridor: not even min_lateral fits beside the person; the robot leads.
  const FollowConfig c;
  const auto field = corridor(0.7);
  const FollowDiagnostics d = place_in(field);
  EXPECT_EQ(d.place_kind, FollowPlace::leading);
  EXPECT_NEAR(d.place.y, 0.0, 0.03);
  EXPECT_NEAR(d.place.x, std::hypot(c.ahead_m, c.lateral_m), 0.03);
  EXPECT_GE(field->distance(d.place), c.place_clearance_m);
}

TEST(FollowPlace, CatchingUpBesideAWallTheBaseDoesNotCutIn) {
  // A 2.6 m corridor with the person walking its centre line at a crutch user's pace; the robot,
  // 0.3 m behind them and 0.95 m to the side (as after a rest it waited out beside them), must
  // regain its place ahead, which the wall narrows toward the person's line. The base is slid
  // toward the person besides, as the blend slides it off the wall, and the proxemic rule holds
  // that motion too (the controller applies it to the blend's command). Inside the band's
  // inner edge the base never moves toward the person, so it overtakes along that edge; before,
  // the rule let it in to the proxemic minimum and the slide carried it to 0.49 m. (What is
  // left is the person's own pace closing on a base just ahead: the proxemic guard's part.)
  const FollowConfig c;
  PersonTracker tracker;
  tracker.configure(PersonTrackerConfig{});
  FollowedPerson target;
  target.configure(FollowedPersonConfig{});
  const Vec2 pace{0.22, 0.0};
  auto person_at = [&](double t) { return pace * t; };
  PersonCandidate z;
  z.kind = CandidateKind::leg_pair;
  z.position = person_at(0.0);
  const int id = tracker.add_confirmed(0.0, z);
  ASSERT_TRUE(target.designate(tracker, id, 0.0));
  FollowTarget law;
  law.configure(c);
  law.set_geometry(Footprint{}, corridor(1.3));
  Pose2 robot{-0.3, 0.95, -0.2};
  law.reset(robot);
  const Vec2 slide{0.0, -0.1};  // off the wall, toward the person's line (map frame, m/s)
  const double dt = 0.02;
  const double max_speed = law.limits().max_speed;
  Vec2 v;  // the base's velocity (map frame), changed at most max_accel
  double closest = 1e9;
  for (int k = 1; k <= 750; ++k) {
    const double t = k * dt;
    if (k % 5 == 0) {  // a measurement every 0.1 s
      z.position = person_at(t);
      ASSERT_TRUE(tracker.update_track(id, t, z));
    }
    ASSERT_EQ(target.update(tracker, t), TargetState::tracking);
    Twist2 u;
    law.compute(t, robot, target, u);
    Vec2 wanted = law.proxemics(robot, robot.rotate_vector(u.linear()) + slide, target);
    if (norm(wanted) > max_speed) wanted = wanted * (max_speed / norm(wanted));
    const Vec2 change = wanted - v;
    const double step = law.limits().max_accel * dt;
    v += norm(change) > step ? change * (step / norm(change)) : change;
    robot = Pose2{robot.x + v.x * dt, robot.y + v.y * dt, robot.yaw + u.omega * dt};
    if (t > 1.0) closest = std::min(closest, law.footprint_distance(robot, person_at(t)));
  }
  EXPECT_GT(robot.x, person_at(15.0).x + 0.5);  // it did get ahead
  EXPECT_GE(closest, c.proxemic_min_m + c.proxemic_margin_m);
}

TEST(FollowPlace, NeverBehindAWallFromThePerson) {
  // A thin wall 0.5 m to the person's left, with free floor beyond it where the configured
  // place lies: that place is free but out of the person's sight. No place on the left is in
  // sight and there is no room ahead either (a wall 0.6 m ahead): the last usable place holds.
  const auto field = floor_with([](Vec2 p) {
    return (p.y >= 0.45 && p.y <= 0.55) || (p.x >= 0.6 && p.x <= 0.7) || std::fabs(p.y) >= 4.0;
  });
  const FollowDiagnostics d = place_in(field);
  EXPECT_EQ(d.place_kind, FollowPlace::held);
}

TEST(FollowPlace, FootprintDistanceMatchesTheShell) {
  // Against a brute-force distance to Pepper's shell polygon, from points all round it.
  FollowTarget law;
  law.configure(FollowConfig{});
  const Footprint fp;
  law.set_geometry(fp, nullptr);
  const Pose2 robot{1.0, -2.0, 0.7};
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-kPi, kPi), range(0.0, 2.0);
  const std::vector<Vec2>& v = fp.vertices();
  for (int i = 0; i < 500; ++i) {
    const Vec2 q = robot.transform(rotate({range(rng), 0.0}, angle(rng)));
    double brute = 1e9;
    for (std::size_t k = 0; k < v.size(); ++k) {
      const Vec2 a = robot.transform(v[k]), b = robot.transform(v[(k + 1) % v.size()]);
      for (int s = 0; s <= 2000; ++s) brute = std::min(brute, norm(q - (a + (b - a) * (s / 2000.0))));
    }
    const double d = law.footprint_distance(robot, q);
    if (fp.contains(rotate(q - robot.position(), -robot.yaw))) {
      EXPECT_EQ(d, 0.0);
    } else {
      EXPECT_NEAR(d, brute, 1e-3);
    }
  }
}

// The yaw rate the law asks for with the robot at robot (no map), for a person at the origin
// walking at v (crutch in the right hand: the person is kept to the robot's right).
// travel: the base's motion (map frame), if given; else the law's own velocity stands for it.
double omega_at(const Pose2& robot, Vec2 v, const FollowConfig& config = FollowConfig{},
                std::optional<Vec2> travel = std::nullopt) {
  Walker w({0.0, 0.0}, v);
  FollowTarget law;
  law.configure(config);
  law.set_geometry(Footprint{}, nullptr);
  law.reset(robot);
  if (travel) law.set_travel(*travel);
  Twist2 u;
  law.compute(0.6, robot, w.target, u);
  return u.omega;
}

TEST(FollowHeading, TurnsSoTheDirectionOfTravelStaysInTheFrontView) {
  // The robot 1.55 m behind its place: it drives along +x at full pace. With the person at the
  // side laser's centre (-100.7 deg) its nose points 41.6 deg left of the travel, in the blind gap
  // between the front and right lasers; the law turns right until the slack (20 deg) is used.
  const FollowConfig c;
  const Vec2 robot{-0.6, 1.0};
  const double bearing = std::atan2(-robot.y, -robot.x);
  const double yaw_person = bearing + c.person_bearing_rad;
  const double yaw_turned = yaw_person - c.person_bearing_slack_rad;
  ASSERT_GT(yaw_person, c.travel_view_rad + c.person_bearing_slack_rad);  // the slack is the limit
  const double w = omega_at({robot.x, robot.y, yaw_person}, {0.3, 0.0});
  EXPECT_NEAR(w, -c.yaw_gain * c.person_bearing_slack_rad, 0.05);
  EXPECT_NEAR(omega_at({robot.x, robot.y, yaw_turned}, {0.3, 0.0}), 0.0, 0.05);  // it settles there
  // There the person is still 10 deg inside the right laser's wedge (70.7-130.7 deg), and the
  // travel within the front laser's 30 deg.
  EXPECT_NEAR(wrap_angle(bearing - yaw_turned), -(c.person_bearing_rad - c.person_bearing_slack_rad), 1e-9);
  EXPECT_LT(std::fabs(wrap_angle(0.0 - yaw_turned)), 0.5236);
  // With no slack the law keeps the person centred instead.
  FollowConfig centred;
  centred.person_bearing_slack_rad = 0.0;
  EXPECT_NEAR(omega_at({robot.x, robot.y, yaw_person}, {0.3, 0.0}, centred), 0.0, 0.05);
}

TEST(FollowHeading, ItIsTheBasesMotionThatIsKeptInView) {
  // The same place, but the base is sliding along +y (the blend's detour round an obstacle):
  // 48 deg left of the nose at the person-centred yaw, so the law turns left, the other way from
  // the one its own velocity (+x) asks for.
  const FollowConfig c;
  const Vec2 robot{-0.6, 1.0};
  const double yaw_person = std::atan2(-robot.y, -robot.x) + c.person_bearing_rad;
  const Pose2 pose{robot.x, robot.y, yaw_person};
  EXPECT_NEAR(omega_at(pose, {0.3, 0.0}, c, Vec2{0.0, 0.3}), c.yaw_gain * c.person_bearing_slack_rad, 0.05);
  // Creeping (below travel_view_min_speed) it does not turn for it; halfway up the ramp, half.
  EXPECT_NEAR(omega_at(pose, {0.3, 0.0}, c, Vec2{0.0, 0.1}), 0.0, 0.05);
  const double mid = 0.5 * (c.travel_view_min_speed_mps + c.travel_view_full_speed_mps);
  EXPECT_NEAR(omega_at(pose, {0.3, 0.0}, c, Vec2{0.0, mid}), 0.5 * c.yaw_gain * c.person_bearing_slack_rad, 0.05);
}

TEST(FollowHeading, TravelTooCloseToThePersonsBearingIsKeptInTheSideLaser) {
  // The base moves 30 deg from the person's direction (closing in on their path): no yaw within
  // the slack puts that in the front view (it would need 50 deg), but both fit the side laser's
  // wedge. The law turns the other way, by 10 deg, so the travel lies 20 deg off the wedge's
  // centre and the person 10 deg off it on the other side.
  const FollowConfig c;
  const Vec2 robot{-0.6, 1.0};
  const double bearing = std::atan2(-robot.y, -robot.x);
  const double yaw_person = bearing + c.person_bearing_rad;
  const double travel = bearing + 0.5236;
  const double w = omega_at({robot.x, robot.y, yaw_person}, {0.3, 0.0}, c, Vec2{0.3 * std::cos(travel), 0.3 * std::sin(travel)});
  EXPECT_NEAR(w, c.yaw_gain * (0.5236 - c.travel_view_rad), 0.05);
  EXPECT_GT(w, 0.0);  // the front view would have asked for a turn the other way
}

TEST(FollowHeading, AStandingRobotKeepsThePersonAtTheSideLasersCentre) {
  // A person standing within the band: the robot holds still and turns no further than to
  // bring them to the centre of its side laser.
  const FollowConfig c;
  const Vec2 robot{0.3, 1.0};
  const double yaw_person = std::atan2(-robot.y, -robot.x) + c.person_bearing_rad;
  EXPECT_NEAR(omega_at({robot.x, robot.y, yaw_person}, {0.0, 0.0}), 0.0, 1e-6);
  EXPECT_NEAR(omega_at({robot.x, robot.y, yaw_person - 0.2}, {0.0, 0.0}), c.yaw_gain * 0.2, 0.02);
}

TEST(FollowHeading, TheConfigCheckNamesTheBadField) {
  FollowConfig c;
  c.person_bearing_slack_rad = 2.0;
  EXPECT_NE(check(c).find("person_bearing_slack"), std::string::npos);
  c = FollowConfig{};
  c.travel_view_full_speed_mps = c.travel_view_min_speed_mps;
  EXPECT_NE(check(c).find("travel_view_full_speed"), std::string::npos);
}

TEST(FollowerMapScreen, LegCandidatesOnMappedObstaclesAreNotPeople) {
  // A door frame's two posts (drawn in the map) look like a pair of legs to the lasers; the
  // person stands in free floor beside them. Only the person is tracked.
  const Vec2 post_a{1.2, 0.35}, post_b{1.2, 0.55};
  const auto field = floor_with([&](Vec2 p) { return norm(p - post_a) < 0.06 || norm(p - post_b) < 0.06; });
  const SensorLayout layout = pepper_sensor_layout();
  Follower follower;
  follower.configure(layout, FollowerConfig{});
  follower.set_geometry(Footprint{}, field);
  const Pose2 robot{0.0, 0.0, 0.0};
  const Vec2 person{1.4, -0.6};
  test::Scene scene;
  scene.circles.push_back({post_a, 0.06});
  scene.circles.push_back({post_b, 0.06});
  scene.circles.push_back({person + Vec2{0.0, 0.1}, 0.06});
  scene.circles.push_back({person - Vec2{0.0, 0.1}, 0.06});
  SensorFrame frame;
  Twist2 u;
  for (int k = 0; k < 20; ++k) {
    const double t = 0.15 * k;
    test::fill_frame(frame, layout, robot, scene, t);
    (void)follower.step(t, robot, frame, Stamped<PersonObservation>{}, u);
  }
  EXPECT_GT(follower.dropped_mapped_candidates(), 0);
  int near_person = 0, near_posts = 0;
  for (int i = 0; i < follower.tracker().count(); ++i) {
    const PersonTrack& t = follower.tracker().track(i);
    if (!t.confirmed()) continue;
    near_person += norm(t.position - person) < 0.3 ? 1 : 0;
    near_posts += norm(t.position - 0.5 * (post_a + post_b)) < 0.4 ? 1 : 0;
  }
  EXPECT_EQ(near_person, 1);
  EXPECT_EQ(near_posts, 0);
  // Without the map the posts are a person too: the screen is what drops them.
  Follower blind;
  blind.configure(layout, FollowerConfig{});
  for (int k = 0; k < 20; ++k) {
    const double t = 0.15 * k;
    test::fill_frame(frame, layout, robot, scene, t);
    (void)blind.step(t, robot, frame, Stamped<PersonObservation>{}, u);
  }
  int posts_blind = 0;
  for (int i = 0; i < blind.tracker().count(); ++i) {
    const PersonTrack& t = blind.tracker().track(i);
    posts_blind += t.confirmed() && norm(t.position - 0.5 * (post_a + post_b)) < 0.4 ? 1 : 0;
  }
  EXPECT_EQ(posts_blind, 1);
}

}  // namespace
}  // namespace walkmate
