// Each simulated person profile shows its signature (spec "Profiles"), and replayed tracks
// follow the recorded positions.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "walkmate/scenario/pedestrian_tracks.hpp"
#include "walkmate/sim/sim_person.hpp"

using namespace walkmate;
using namespace walkmate::sim;

namespace {
Scenario corridor(UserProfile p, ContactPoint c = ContactPoint::back) {
  Scenario s;
  s.name = "t";
  s.start = {0.0, 0.0, 0.0};
  s.mode = ControlMode::assisted;
  s.route = {{200.0, 0.0}};
  s.user.profile = p;
  s.user.contact = c;
  s.seed = 42;
  return s;
}

struct Trace {
  std::vector<double> t, fx, fy, speed_wanted;
  std::vector<bool> stopped;
};

// The robot follows the person's wish exactly (a perfect compliant robot), or stands still.
Trace walk(const Scenario& s, double duration, bool robot_moves) {
  SimPerson person(s, std::nullopt, 7);
  Pose2 robot = s.start;
  Trace tr;
  const double dt = 0.02;
  Polygon fp;
  for (double t = 0.0; t < duration; t += dt) {
    transform_polygon(pepper_shell_footprint(), robot, fp);
    const Vec2 v = robot_moves ? person.state().wanted_velocity : Vec2{};
    const PersonState& ps = person.update(t, dt, robot, v, fp);
    if (robot_moves) robot = {robot.x + ps.wanted_velocity.x * dt, robot.y + ps.wanted_velocity.y * dt, 0.0};
    tr.t.push_back(t);
    tr.fx.push_back(ps.push.force.x);
    tr.fy.push_back(ps.push.force.y);
    tr.speed_wanted.push_back(norm(ps.wanted_velocity));
    tr.stopped.push_back(ps.stopped);
  }
  return tr;
}

double mean(const std::vector<double>& v, std::size_t a, std::size_t b) {
  double s = 0.0;
  for (std::size_t i = a; i < b; ++i) s += v[i];
  return s / static_cast<double>(b - a);
}
}  // namespace

TEST(SimPerson, SteadyPushesTenToTwentyNewtonsAgainstAStillRobot) {
  const Trace tr = walk(corridor(UserProfile::steady), 10.0, false);
  const double f = mean(tr.fx, 250, 500);  // 5..10 s
  EXPECT_GE(f, 10.0);
  EXPECT_LE(f, 25.0);
  for (bool st : tr.stopped) EXPECT_FALSE(st);
}

TEST(SimPerson, SteadyWalkingPushIsModerate) {
  const Trace tr = walk(corridor(UserProfile::steady), 30.0, true);
  EXPECT_NEAR(mean(tr.speed_wanted, 500, 1500), 0.30, 0.02);
}

TEST(SimPerson, TremorOscillatesAtFourToSixHertz) {
  const Scenario s = corridor(UserProfile::tremor);
  SimPerson probe(s, std::nullopt, 7);
  const double f_drawn = probe.tremor_hz();
  ASSERT_GE(f_drawn, 4.0);
  ASSERT_LE(f_drawn, 6.0);
  const Trace tr = walk(s, 10.0, false);
  // Zero crossings of the detrended push over 2..10 s, excluding freezes.
  std::size_t a = 100, b = tr.fx.size();
  for (std::size_t i = a; i < tr.fx.size(); ++i) {
    if (tr.stopped[i]) {
      b = i;
      break;
    }
  }
  ASSERT_GT(b - a, 200u) << "a freeze too early for the measurement";
  const double m = mean(tr.fx, a, b);
  int crossings = 0;
  for (std::size_t i = a + 1; i < b; ++i) {
    if ((tr.fx[i - 1] - m) * (tr.fx[i] - m) < 0.0) ++crossings;
  }
  const double measured = crossings / 2.0 / (static_cast<double>(b - a) * 0.02);
  EXPECT_NEAR(measured, f_drawn, 0.35);
  // About 30 % of the push: peak-to-peak about 60 % of the mean.
  double lo = 1e9, hi = -1e9;
  for (std::size_t i = a; i < b; ++i) lo = std::min(lo, tr.fx[i]), hi = std::max(hi, tr.fx[i]);
  EXPECT_NEAR((hi - lo) / m, 0.6, 0.1);
}

TEST(SimPerson, TremorFreezesForOneToThreeSeconds) {
  const Trace tr = walk(corridor(UserProfile::tremor), 120.0, true);
  int episodes = 0;
  double longest = 0.0, shortest = 1e9, run = 0.0;
  for (std::size_t i = 0; i < tr.stopped.size(); ++i) {
    if (tr.stopped[i]) {
      run += 0.02;
    } else if (run > 0.0) {
      ++episodes;
      longest = std::max(longest, run), shortest = std::min(shortest, run);
      run = 0.0;
    }
  }
  EXPECT_GE(episodes, 3);
  EXPECT_GE(shortest, 0.98);
  EXPECT_LE(longest, 3.02);
}

TEST(SimPerson, FatigueFadesSpeedByHalfOverTenMinutesWithRests) {
  const Trace tr = walk(corridor(UserProfile::fatigue), 620.0, true);
  auto walking_speed = [&](double t0, double t1) {
    double s = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < tr.t.size(); ++i) {
      if (tr.t[i] >= t0 && tr.t[i] < t1 && !tr.stopped[i]) s += tr.speed_wanted[i], ++n;
    }
    return n > 0 ? s / n : 0.0;
  };
  const double early = walking_speed(2.0, 20.0), late = walking_speed(595.0, 620.0);
  EXPECT_NEAR(late / early, 0.5, 0.06);
  int rests = 0;
  for (std::size_t i = 1; i < tr.stopped.size(); ++i) rests += tr.stopped[i] && !tr.stopped[i - 1];
  EXPECT_GE(rests, 8);  // a rest every 35-60 s plus 5-10 s of rest
}

TEST(SimPerson, HemiplegicPushesFromOneSideAndWeaker) {
  const Trace hemi = walk(corridor(UserProfile::hemiplegic), 10.0, false);
  const Trace steady = walk(corridor(UserProfile::steady), 10.0, false);
  EXPECT_LT(mean(hemi.fx, 250, 500), 0.75 * mean(steady.fx, 250, 500));
  const double lateral = mean(hemi.fy, 250, 500);
  EXPECT_GT(std::fabs(lateral), 1.0);
  SimPerson p(corridor(UserProfile::hemiplegic), std::nullopt, 7);
  Polygon fp;
  transform_polygon(pepper_shell_footprint(), Pose2{}, fp);
  const PersonState& ps = p.update(0.0, 0.02, Pose2{}, {}, fp);
  EXPECT_NE(ps.push.lateral_offset, 0.0);
  // The hands off the midline and the sideways push are on the same side.
  EXPECT_GT(ps.push.lateral_offset * lateral, 0.0);
}

TEST(SimPerson, HeavyLeanerLeansAndPushesHarder) {
  const Trace heavy = walk(corridor(UserProfile::heavy_leaner), 10.0, false);
  const Trace steady = walk(corridor(UserProfile::steady), 10.0, false);
  EXPECT_GE(mean(heavy.fx, 250, 500) / mean(steady.fx, 250, 500), 2.0);
  SimPerson p(corridor(UserProfile::heavy_leaner), std::nullopt, 7);
  Polygon fp;
  transform_polygon(pepper_shell_footprint(), Pose2{}, fp);
  EXPECT_GT(p.update(0.0, 0.02, Pose2{}, {}, fp).push.lean_load, 50.0);
}

TEST(SimPerson, ForceScaleMultipliesThePush) {
  Scenario s = corridor(UserProfile::steady);
  const double base = mean(walk(s, 10.0, false).fx, 250, 500);
  s.user.force_scale = 0.5;
  EXPECT_NEAR(mean(walk(s, 10.0, false).fx, 250, 500), 0.5 * base, 0.05 * base);
}

TEST(SimPerson, CrutchWalksWithoutContactAndStops) {
  Scenario s = corridor(UserProfile::crutch);
  s.mode = ControlMode::follow;
  SimPerson p(s, std::nullopt, 3);
  const Pose2 robot{0.0, 5.0, 0.0};  // far to the side: never in the way
  Polygon fp;
  transform_polygon(pepper_shell_footprint(), robot, fp);
  int stops = 0;
  bool prev = false;
  double travelled = 0.0;
  Vec2 last = p.state().position;
  for (double t = 0.0; t < 100.0; t += 0.02) {
    const PersonState& ps = p.update(t, 0.02, robot, {}, fp);
    EXPECT_FALSE(ps.in_contact);
    stops += ps.stopped && !prev;
    prev = ps.stopped;
    travelled += norm(ps.position - last);
    last = ps.position;
  }
  EXPECT_GE(stops, 2);
  EXPECT_GT(travelled, 12.0);
  EXPECT_LT(travelled, 20.0);  // 0.2 m/s minus the stops
}

TEST(SimPerson, ReplayedTrackFollowsTheRecordedPositions) {
  const PedestrianTracks tracks = load_pedestrian_tracks(WALKMATE_MAPS_DIR "/pedestrians/crowds_zara01.txt");
  const auto& samples = tracks.by_id.at(5);
  const Pose2 transform{-6.665, -5.76, -1.71};
  const ReplayedTrack track(samples, 0.04, 3.0, transform);
  Scenario s = corridor(UserProfile::crutch);
  s.mode = ControlMode::follow;
  SimPerson p(s, track, 3);
  const Pose2 robot{50.0, 50.0, 0.0};
  Polygon fp;
  transform_polygon(pepper_shell_footprint(), robot, fp);
  EXPECT_NEAR(norm(p.state().position - transform.transform(samples.front().position)), 0.0, 1e-9);
  double worst = 0.0;
  for (double t = 0.02; t < track.end_time(); t += 0.02) {
    const PersonState& ps = p.update(t, 0.02, robot, {}, fp);
    worst = std::max(worst, norm(ps.position - track.position_at(t)));
  }
  EXPECT_LT(worst, 1e-6);
  // Every recorded sample is passed through: frame k at (frame_k - frame_0) * 0.04 * 3 s.
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const double t = (samples[k].frame - samples.front().frame) * 0.04 * 3.0;
    EXPECT_LT(norm(track.position_at(t) - transform.transform(samples[k].position)), 1e-9);
  }
}
