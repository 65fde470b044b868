// The scenario crowd (issue 9): a recorded scene's other pedestrians, parsed strictly, selected
// from the real ETH/UCY files and replayed in the simulator's world truth.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "walkmate/core/error.hpp"
#include "walkmate/scenario/crowd.hpp"
#include "walkmate/scenario/pedestrian_tracks.hpp"
#include "walkmate/scenario/scenario.hpp"
#include "walkmate/sim/polygon.hpp"
#include "walkmate/sim/world.hpp"

namespace walkmate {
namespace {

const std::string kScenarios = std::string(WALKMATE_MAPS_DIR) + "/scenarios/";
const std::string kZara = std::string(WALKMATE_MAPS_DIR) + "/pedestrians/crowds_zara01.txt";

// A scenario text next to the real scenarios, so that relative paths resolve like theirs.
Scenario parse(const std::string& body) {
  return parse_scenario("version: 1\nname: t\nmap: ../aaf_care_home.yaml\nstart: {x: -3.68, y: 0.17}\nmode: follow\n" + body,
                        kScenarios + "inline.yaml");
}

const std::string kTrack =
    "user:\n  profile: crutch\n  track: {file: ../pedestrians/crowds_zara01.txt, id: 43, frame_dt: 0.04, time_scale: 5.0,\n"
    "          transform: {x: 0.18, y: -14.089, yaw: 1.581}}\n";

TEST(Crowd, DefaultsComeFromTheUserTrack) {
  const Scenario s = parse(kTrack + "crowd: {within_m: 3}\n");
  ASSERT_TRUE(s.crowd && s.user.track);
  EXPECT_EQ(s.crowd->path, s.user.track->path);
  EXPECT_DOUBLE_EQ(s.crowd->time_scale, 5.0);
  EXPECT_DOUBLE_EQ(s.crowd->transform.yaw, 1.581);
  EXPECT_DOUBLE_EQ(s.crowd->radius, 0.25);
}

TEST(Crowd, IsStrictlyParsed) {
  EXPECT_THROW(parse(kTrack + "crowd: {within: 3}\n"), InputError);            // unknown key
  EXPECT_THROW(parse(kTrack + "crowd: {exclude: [1.5]}\n"), InputError);       // not an id
  EXPECT_THROW(parse(kTrack + "crowd: {radius: 0}\n"), InputError);            // out of range
  EXPECT_THROW(parse(kTrack + "crowd: {max_people: 0}\n"), InputError);
  // Without a user track the file is required.
  EXPECT_THROW(parse("route: [{x: -3.7, y: -5}]\ncrowd: {time_scale: 2}\n"), InputError);
  EXPECT_NO_THROW(parse("route: [{x: -3.7, y: -5}]\ncrowd: {file: ../pedestrians/crowds_zara01.txt}\n"));
}

TEST(Crowd, SelectsThePeopleNearTheUserOnTheUsersClock) {
  const Scenario s = parse(kTrack + "crowd: {within_m: 3}\n");
  const std::vector<CrowdMember> crowd = load_crowd(s);
  const PedestrianTracks file = load_pedestrian_tracks(kZara);
  const std::vector<TrackSample>& user = file.by_id.at(43);
  const ReplayedTrack user_track(user, 0.04, 5.0, s.user.track->transform);
  ASSERT_FALSE(crowd.empty());
  for (const CrowdMember& m : crowd) {
    EXPECT_NE(m.id, 43) << "the user is not in their own crowd";
    // Scene time 0 is the user's first frame: a member's sample at frame f is at
    // (f - first) * frame_dt * time_scale, at the transformed recorded position.
    const TrackSample& first = file.by_id.at(m.id).front();
    const double t = (first.frame - user.front().frame) * 0.04 * 5.0;
    if (t >= 0.0) {
      const Vec2 p = s.user.track->transform.transform(first.position);
      EXPECT_NEAR(norm(m.track.position_at(t) - p), 0.0, 1e-9);
    }
    double closest = 1e9;
    for (std::size_t i = 0; i < user_track.times().size(); ++i) {
      const double tu = user_track.times()[i];
      if (tu < m.track.start_time() || tu > m.track.end_time()) continue;
      closest = std::min(closest, norm(m.track.position_at(tu) - user_track.positions()[i]));
    }
    EXPECT_LE(closest, 3.0) << "id " << m.id;
  }
  // max_people keeps the nearest; exclude removes by id.
  const Scenario two = parse(kTrack + "crowd: {within_m: 3, max_people: 2}\n");
  EXPECT_EQ(load_crowd(two).size(), 2u);
  const Scenario ex = parse(kTrack + "crowd: {within_m: 3, exclude: [" + std::to_string(crowd.front().id) + "]}\n");
  EXPECT_EQ(load_crowd(ex).size(), crowd.size() - 1);
  EXPECT_THROW(load_crowd(parse(kTrack + "crowd: {exclude: [999999]}\n")), InputError);
  EXPECT_THROW(load_crowd(parse(kTrack + "crowd: {within_m: 0.001}\n")), InputError);  // nobody left
}

TEST(Crowd, ValidateChecksTheFile) {
  const auto ok = validate_scenario(kScenarios + "follow_care_home_zara_crowd.yaml");
  EXPECT_TRUE(ok.empty()) << ok.front();
}

// A straight recorded walk through where the robot stands.
ReplayedTrack straight_walk(double t0, double t1) {
  std::vector<TrackSample> samples;
  for (int k = 0; k <= 10; ++k) samples.push_back({static_cast<double>(k) * 10.0, Vec2{-3.0 + 0.6 * k, 0.0}});
  return ReplayedTrack(samples, (t1 - t0) / 100.0, 1.0, Pose2{}, -t0 / ((t1 - t0) / 100.0));
}

sim::Polygon square(Vec2 c, double h) { return {{c.x - h, c.y - h}, {c.x + h, c.y - h}, {c.x + h, c.y + h}, {c.x - h, c.y + h}}; }

OccupancyGrid open_floor() { return OccupancyGrid(200, 200, 0.05, Pose2{-5.0, -5.0, 0.0}, Cell::free); }

TEST(CrowdWorld, PresentOnlyWhileItsRecordingRunsAndSeenByRays) {
  sim::World w(open_floor(), {});
  w.set_crowd({straight_walk(2.0, 12.0)}, 0.25);
  const sim::Polygon far_away = square({0.0, 4.0}, 0.2);
  EXPECT_TRUE(w.crowd_now().empty());
  for (int k = 0; k < 50; ++k) w.step_crowd(0.02, far_away, 0.3);  // t = 1 s: not yet
  EXPECT_TRUE(w.crowd_now().empty());
  EXPECT_GT(w.raycast({-3.0, -2.0}, kPi / 2, 3.0), 2.9);
  for (int k = 0; k < 100; ++k) w.step_crowd(0.02, far_away, 0.3);  // t = 3 s: walking
  ASSERT_EQ(w.crowd_now().size(), 1u);
  EXPECT_NEAR(w.crowd_now()[0].centre.x, -3.0 + 6.0 * 0.1, 1e-6);
  EXPECT_NEAR(w.raycast({w.crowd_now()[0].centre.x, -2.0}, kPi / 2, 3.0), 1.75, 1e-6);
  EXPECT_EQ(w.distance(square({w.crowd_now()[0].centre.x, -1.0}, 0.2), false).kind, sim::TruthKind::moving);
  for (int k = 0; k < 500; ++k) w.step_crowd(0.02, far_away, 0.3);  // t = 13 s: gone
  EXPECT_TRUE(w.crowd_now().empty());
}

TEST(CrowdWorld, WalksRoundAStandingRobotAndIsNeverPushed) {
  sim::World w(open_floor(), {});
  w.set_crowd({straight_walk(0.0, 10.0)}, 0.25);
  const sim::Polygon robot = square({0.0, 0.05}, 0.25);  // in the recorded path
  double closest = 1e9;
  for (int k = 0; k < 500; ++k) {
    w.step_crowd(0.02, robot, 0.3);
    ASSERT_EQ(w.crowd_now().size(), 1u);
    closest = std::min(closest, sim::point_polygon_distance(robot, w.crowd_now()[0].centre));
  }
  EXPECT_GE(closest, 0.25 + 0.3 - 1e-6) << "keeps its distance";
  EXPECT_GT(w.crowd_now()[0].centre.x, 1.5) << "and gets past";
  // The robot drives up to a member: the member does not move away from it.
  sim::World v(open_floor(), {});
  v.set_crowd({straight_walk(0.0, 1000.0)}, 0.25);  // nearly standing at x = -3
  v.step_crowd(0.02, square({0.0, 3.0}, 0.25), 0.3);
  const Vec2 before = v.crowd_now()[0].centre;
  for (int k = 0; k < 20; ++k) v.step_crowd(0.02, square({-3.0 + 0.6, 0.0}, 0.25), 0.3);
  EXPECT_LE(sim::point_polygon_distance(square({-2.4, 0.0}, 0.25), v.crowd_now()[0].centre),
            sim::point_polygon_distance(square({-2.4, 0.0}, 0.25), before) + 1e-9);
}


TEST(CrowdWorld, AMemberRecordedOnTheRobotsStartIsNotThereAtTimeZero) {
  // Placed into a building, a recorded scene can put someone where the robot starts (12 of the
  // 20 follow-walk collisions of a 2,081-run campaign came at t = 0). They enter once the
  // robot has moved out of their way, as a member whose recording starts there does.
  sim::World w(open_floor(), {});
  w.set_crowd({straight_walk(0.0, 12.0), straight_walk(0.0, 12.0)}, 0.25);
  ASSERT_EQ(w.crowd_now().size(), 2u);
  const sim::Polygon far = square({5.0, 3.0}, 0.25);
  w.keep_crowd_off_start(far, 0.3);
  EXPECT_EQ(w.crowd_now().size(), 2u) << "members away from the robot stay";
  sim::World v(open_floor(), {});
  v.set_crowd({straight_walk(0.0, 12.0)}, 0.25);
  const sim::Polygon on_start = square({-3.0, 0.1}, 0.25);
  v.keep_crowd_off_start(on_start, 0.3);
  EXPECT_TRUE(v.crowd_now().empty());
  for (int k = 0; k < 50; ++k) v.step_crowd(0.02, on_start, 0.3);
  EXPECT_TRUE(v.crowd_now().empty()) << "still blocked by the robot";
  const sim::Polygon moved_away = square({-3.0, 2.0}, 0.25);
  v.step_crowd(0.02, moved_away, 0.3);
  ASSERT_EQ(v.crowd_now().size(), 1u);
  EXPECT_GE(sim::point_polygon_distance(moved_away, v.crowd_now()[0].centre), 0.25 + 0.3);
}

TEST(CrowdWorld, EntersTheSceneOnlyWhereTheRobotIsNotInTheWay) {
  // A recording that starts (t = 2 s) where the robot stands: the member does not appear on
  // the robot's shell. It waits, unseen, and enters once the robot has moved out of reach.
  sim::World w(open_floor(), {});
  w.set_crowd({straight_walk(2.0, 12.0)}, 0.25);
  const sim::Polygon on_start = square({-3.0, 0.1}, 0.25);
  for (int k = 0; k < 150; ++k) w.step_crowd(0.02, on_start, 0.3);  // t = 3 s: due, but blocked
  EXPECT_TRUE(w.crowd_now().empty());
  const sim::Polygon moved_away = square({-3.0, 2.0}, 0.25);
  w.step_crowd(0.02, moved_away, 0.3);
  ASSERT_EQ(w.crowd_now().size(), 1u);
  EXPECT_GE(sim::point_polygon_distance(moved_away, w.crowd_now()[0].centre), 0.25 + 0.3);
  // It then catches up with its recording.
  for (int k = 0; k < 250; ++k) w.step_crowd(0.02, moved_away, 0.3);  // t = 8 s
  ASSERT_EQ(w.crowd_now().size(), 1u);
  EXPECT_NEAR(w.crowd_now()[0].centre.x, -3.0 + 6.0 * 0.6, 0.05);
}

}  // namespace
}  // namespace walkmate
