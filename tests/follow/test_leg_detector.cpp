// Leg detection on ray-cast scans: legs at known places, seen by a dense 360-beam ring and by
// Pepper's sparse 3 x 15-beam layout.
#include <gtest/gtest.h>

#include <cmath>

#include "follow/scan_sim.hpp"
#include "walkmate/core/error.hpp"
#include "walkmate/follow/leg_detector.hpp"

namespace walkmate {
namespace {

using test::Scene;

// The candidate nearest to p, or nullptr.
const PersonCandidate* nearest(const PersonCandidates& c, Vec2 p) {
  const PersonCandidate* best = nullptr;
  for (int i = 0; i < c.count; ++i) {
    if (best == nullptr || norm(c[i].position - p) < norm(best->position - p)) best = &c.items[static_cast<std::size_t>(i)];
  }
  return best;
}

Status run(LegDetector& d, const SensorLayout& layout, const Pose2& pose, const Scene& scene, PersonCandidates& out) {
  std::vector<std::vector<float>> scans;
  std::vector<ScanView> views;
  for (const LaserSpec& s : layout.lasers) scans.push_back(test::cast_scan(s, pose, scene));
  for (const auto& s : scans) views.push_back(ScanView{s.data(), static_cast<int>(s.size())});
  return d.detect(pose, views.data(), static_cast<int>(views.size()), out);
}

TEST(LegDetector, DenseRingFindsLegPairsAtTheirCentres) {
  const SensorLayout layout = test::ring_layout(360);
  LegDetector d;
  d.configure(layout, LegDetectorConfig{});
  Scene scene;
  const Pose2 robot{1.0, -2.0, 0.7};
  const Vec2 people[] = {{3.5, -1.0}, {0.0, 0.5}, {-1.5, -4.0}};
  // Walking toward the robot: the legs stand side by side across the line of sight.
  for (const Vec2& p : people) test::add_legs(scene, p, normalized(robot.position() - p) * 0.3, 0.0);
  // A wall 4 m away and a long table edge: nothing leg-like there.
  scene.walls.push_back({{-4.0, 2.5}, {6.0, 2.5}});
  scene.walls.push_back({{5.0, -5.0}, {5.0, 2.5}});
  PersonCandidates out;
  ASSERT_EQ(run(d, layout, robot, scene, out), Status::ok);
  EXPECT_EQ(out.count, 3);
  for (const Vec2& p : people) {
    const PersonCandidate* c = nearest(out, p);
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c->kind, CandidateKind::leg_pair) << p.x << "," << p.y;
    EXPECT_LT(norm(c->position - p), 0.06) << p.x << "," << p.y;
  }
  // Nearest first.
  for (int i = 1; i < out.count; ++i) EXPECT_LE(out[i - 1].range_m, out[i].range_m);
}

TEST(LegDetector, DenseRingRejectsWallsAndWideObjects) {
  const SensorLayout layout = test::ring_layout(720);
  LegDetector d;
  d.configure(layout, LegDetectorConfig{});
  Scene scene;
  scene.walls.push_back({{-3.0, 1.5}, {3.0, 1.5}});    // a corridor wall
  scene.walls.push_back({{-3.0, -1.5}, {3.0, -1.0}});  // the other one, oblique
  scene.circles.push_back({{2.0, 0.0}, 0.5});          // a 1 m pillar: wider than a body
  PersonCandidates out;
  ASSERT_EQ(run(d, layout, Pose2{}, scene, out), Status::ok);
  EXPECT_EQ(out.count, 0);
}

TEST(LegDetector, PepperSparseLayoutSeesAPersonInFrontAndAtTheSide) {
  const SensorLayout layout = pepper_sensor_layout();
  LegDetector d;
  d.configure(layout, LegDetectorConfig{});
  const Pose2 robot{2.0, 1.0, 0.3};
  // In front (front laser) and to the left at 100 deg (left laser), 1-2 m away: 1-3 beams each.
  const Vec2 front = robot.transform({1.6, 0.1});
  const Vec2 left = robot.transform(rotate({1.2, 0.0}, 100.0 * kPi / 180.0));
  int seen_front = 0, seen_left = 0;
  // Several stride phases: the legs move, the beams do not.
  for (int k = 0; k < 10; ++k) {
    Scene scene;
    const double t = 0.11 * k;
    test::add_legs(scene, front, rotate({1.0, 0.0}, robot.yaw), t);
    test::add_legs(scene, left, rotate({0.0, 1.0}, robot.yaw), t);
    scene.walls.push_back({robot.transform({3.0, -3.0}), robot.transform({3.0, 3.0})});
    PersonCandidates out;
    ASSERT_EQ(run(d, layout, robot, scene, out), Status::ok);
    const PersonCandidate* f = nearest(out, front);
    const PersonCandidate* l = nearest(out, left);
    if (f != nullptr && norm(f->position - front) < 0.25) ++seen_front;
    if (l != nullptr && norm(l->position - left) < 0.25) ++seen_left;
    // Whatever else was found lies near a person, not on the wall 3 m ahead.
    for (int i = 0; i < out.count; ++i) {
      EXPECT_LT(std::min(norm(out[i].position - front), norm(out[i].position - left)), 0.35) << "phase " << k;
    }
  }
  EXPECT_GE(seen_front, 9);
  EXPECT_GE(seen_left, 9);
}

TEST(LegDetector, PepperSeesASimulatedBodyAsABlob) {
  // The scenario simulator's person is a 0.25 m radius circle: a body-wide blob of 3-4 beams.
  const SensorLayout layout = pepper_sensor_layout();
  LegDetector d;
  d.configure(layout, LegDetectorConfig{});
  Scene scene;
  const Vec2 body{1.8, 0.2};
  scene.circles.push_back({body, 0.25});
  PersonCandidates out;
  ASSERT_EQ(run(d, layout, Pose2{}, scene, out), Status::ok);
  ASSERT_EQ(out.count, 1);
  EXPECT_EQ(out[0].kind, CandidateKind::blob);
  EXPECT_LT(norm(out[0].position - body), 0.12);
}

TEST(LegDetector, LegsBeyondTheLaserWedgesAreNotSeen) {
  // Pepper is blind between 30 and 70 deg and behind (131-229 deg).
  const SensorLayout layout = pepper_sensor_layout();
  LegDetector d;
  d.configure(layout, LegDetectorConfig{});
  Scene scene;
  test::add_legs(scene, rotate({1.2, 0.0}, 50.0 * kPi / 180.0), {}, 0.0);
  test::add_legs(scene, {-1.2, 0.0}, {}, 0.0);
  PersonCandidates out;
  ASSERT_EQ(run(d, layout, Pose2{}, scene, out), Status::ok);
  EXPECT_EQ(out.count, 0);
}

TEST(LegDetector, TrackHintsKeepSideBySideWalkersApart) {
  // Two people 0.5 m apart, legs 0.3 m apart each: the inner legs of the two (0.2 m apart) are
  // each other's nearest and pair across the people; with the tracker's hints they do not.
  const SensorLayout layout = test::ring_layout(720);
  LegDetector d;
  d.configure(layout, LegDetectorConfig{});
  Scene scene;
  for (double y : {-0.15, 0.15, 0.35, 0.65}) scene.circles.push_back({{2.0, y}, 0.06});
  const Vec2 a{2.0, 0.0}, b{2.0, 0.5};
  PersonCandidates out;
  ASSERT_EQ(run(d, layout, Pose2{}, scene, out), Status::ok);
  bool straddles = false;
  for (int i = 0; i < out.count; ++i) straddles = straddles || (out[i].kind == CandidateKind::leg_pair && std::fabs(out[i].position.y - 0.25) < 0.05);
  EXPECT_TRUE(straddles);  // the mix-up the hints are for
  const Vec2 hints[] = {a, b};
  d.set_hints(hints, 2);
  ASSERT_EQ(run(d, layout, Pose2{}, scene, out), Status::ok);
  ASSERT_EQ(out.count, 2);
  EXPECT_EQ(out[0].kind, CandidateKind::leg_pair);
  EXPECT_EQ(out[1].kind, CandidateKind::leg_pair);
  EXPECT_LT(std::min(norm(out[0].position - a), norm(out[1].position - a)), 0.08);
  EXPECT_LT(std::min(norm(out[0].position - b), norm(out[1].position - b)), 0.08);
}

TEST(LegDetector, ATrackedPersonsLegDoesNotPairWithAStrangersLeg) {
  // The tracked person shows one leg (the other hidden); a newcomer's leg 0.4 m beyond it, far
  // from every track. Without hints the two pair, and the midpoint pulled the person's track
  // toward the newcomer until it followed them; with hints a leg near a tracked person pairs only
  // with another leg near that same person.
  const SensorLayout layout = test::ring_layout(720);
  LegDetector d;
  d.configure(layout, LegDetectorConfig{});
  Scene scene;
  const Vec2 person{2.0, 0.0}, leg{2.0, 0.1}, stranger{2.0, 0.5};
  scene.circles.push_back({leg, 0.06});
  scene.circles.push_back({stranger, 0.06});
  PersonCandidates out;
  ASSERT_EQ(run(d, layout, Pose2{}, scene, out), Status::ok);
  ASSERT_EQ(out.count, 1);
  EXPECT_EQ(out[0].kind, CandidateKind::leg_pair);
  d.set_hints(&person, 1);
  ASSERT_EQ(run(d, layout, Pose2{}, scene, out), Status::ok);
  ASSERT_EQ(out.count, 2);
  EXPECT_EQ(out[0].kind, CandidateKind::single_leg);
  EXPECT_EQ(out[1].kind, CandidateKind::single_leg);
  const PersonCandidate* c = nearest(out, person);
  ASSERT_NE(c, nullptr);
  EXPECT_LT(norm(c->position - leg), 0.08);
}

TEST(LegDetector, TrackHintsCutOneContourOfTwoPeopleInTwo) {
  // Two bodies touching side by side in the right laser's view, 1.1 m away: Pepper's beams
  // (4 deg apart) see one continuous contour, a body-wide blob whose centre lies between them.
  // A passer-by brushing past the followed person this way is how the person's track went over
  // to the stranger; with the tracker's hints the contour is cut where the nearest person
  // changes, and each piece is a candidate near its own person.
  const SensorLayout layout = pepper_sensor_layout();
  LegDetector d;
  d.configure(layout, LegDetectorConfig{});
  const double bearing = -100.7 * kPi / 180.0;  // the right laser's centre
  const Vec2 a = rotate({1.1, 0.0}, bearing);
  const Vec2 b = a + rotate({0.0, 0.46}, bearing);  // beside a across the line of sight
  Scene scene;
  scene.circles.push_back({a, 0.25});
  scene.circles.push_back({b, 0.2});
  PersonCandidates out;
  ASSERT_EQ(run(d, layout, Pose2{}, scene, out), Status::ok);
  ASSERT_EQ(out.count, 1);  // the merge the cut is for
  EXPECT_EQ(out[0].kind, CandidateKind::blob);
  EXPECT_GT(norm(out[0].position - a), 0.12);
  EXPECT_GT(norm(out[0].position - b), 0.12);
  const Vec2 hints[] = {a, b};
  d.set_hints(hints, 2);
  ASSERT_EQ(run(d, layout, Pose2{}, scene, out), Status::ok);
  ASSERT_EQ(out.count, 2);
  for (const Vec2& p : {a, b}) {
    const PersonCandidate* c = nearest(out, p);
    ASSERT_NE(c, nullptr);
    EXPECT_LT(norm(c->position - p), 0.12) << p.x << "," << p.y;
  }
  // One hint alone never cuts a contour (a person's own body stays one candidate).
  d.set_hints(hints, 1);
  ASSERT_EQ(run(d, layout, Pose2{}, scene, out), Status::ok);
  EXPECT_EQ(out.count, 1);
}

TEST(LegDetector, RejectsBadFramesAndWorksOnSensorFrames) {
  const SensorLayout layout = pepper_sensor_layout();
  LegDetector d;
  PersonCandidates out;
  SensorFrame frame;
  EXPECT_EQ(d.detect(Pose2{}, frame, 0.0, 0.3, out), Status::not_configured);
  d.configure(layout, LegDetectorConfig{});
  EXPECT_EQ(d.detect(Pose2{}, frame, 0.0, 0.3, out), Status::input_stale_laser);
  Scene scene;
  test::add_legs(scene, {1.5, 0.0}, {}, 0.0);
  test::fill_frame(frame, layout, Pose2{}, scene, 1.0);
  ASSERT_EQ(d.detect(Pose2{}, frame, 1.05, 0.3, out), Status::ok);
  EXPECT_GE(out.count, 1);
  EXPECT_EQ(d.detect(Pose2{}, frame, 2.0, 0.3, out), Status::input_stale_laser);  // too old
  frame.lasers[0].value.ranges[3] = std::nanf("");
  EXPECT_EQ(d.detect(Pose2{}, frame, 1.05, 0.3, out), Status::input_invalid_laser);
  EXPECT_EQ(out.count, 0);
  frame.lasers[0].value.ranges[3] = 1.0f;
  frame.lasers[0].value.beam_count = 14;
  EXPECT_EQ(d.detect(Pose2{}, frame, 1.05, 0.3, out), Status::input_invalid_laser);
}

TEST(LegDetector, ConfigCheckNamesTheField) {
  LegDetectorConfig c;
  EXPECT_EQ(check(c), "");
  c.leg_width_max_m = 0.01;
  EXPECT_NE(check(c).find("follow.detector.leg_width_max"), std::string::npos);
  c = LegDetectorConfig{};
  c.max_range_m = c.min_range_m;
  EXPECT_NE(check(c).find("follow.detector.max_range"), std::string::npos);
  LegDetector d;
  EXPECT_THROW(d.configure(pepper_sensor_layout(), c), InputError);
  EXPECT_THROW(d.configure(SensorLayout{}, LegDetectorConfig{}), InputError);
  EXPECT_NO_THROW(d.configure(test::ring_layout(1440), LegDetectorConfig{}));
  EXPECT_THROW(d.configure(test::ring_layout(1441), LegDetectorConfig{}), InputError);
}

}  // namespace
}  // namespace walkmate
