// The tracker on ray-cast ring scans of walking people: identity through an occlusion and when
// people pass or cross; the followed person is never handed to a stranger.
#include <gtest/gtest.h>

#include <functional>
#include <map>

#include "follow/scan_sim.hpp"
#include "walkmate/core/error.hpp"
#include "walkmate/follow/followed_person.hpp"
#include "walkmate/follow/leg_detector.hpp"
#include "walkmate/follow/person_tracker.hpp"

namespace walkmate {
namespace {

struct Walker {
  std::function<Vec2(double)> at;  // position at time t
  double from = -1e9, to = 1e9;     // present in the scene during [from, to]
  bool present(double t) const { return t >= from && t <= to; }
  Vec2 velocity(double t) const { return (at(t + 0.05) - at(t - 0.05)) / 0.1; }
};

Walker line(Vec2 start, Vec2 velocity, double t0 = 0.0) {
  return Walker{[=](double t) { return start + velocity * (t - t0); }};
}

class Rig {
 public:
  explicit Rig(int beams = 360) : layout_(test::ring_layout(beams)) {
    detector_.configure(layout_, LegDetectorConfig{});
    tracker_.configure(PersonTrackerConfig{});
  }
  void step(double t, const std::vector<Walker>& walkers, const test::Scene& statics = {}) {
    test::Scene scene = statics;
    for (const Walker& w : walkers) {
      if (w.present(t)) test::add_legs(scene, w.at(t), w.velocity(t), t);
    }
    const std::vector<float> r = test::cast_scan(layout_.lasers[0], Pose2{}, scene, &rng_, 0.01);
    const ScanView v{r.data(), static_cast<int>(r.size())};
    PersonCandidates c;
    ASSERT_EQ(detector_.detect(Pose2{}, &v, 1, c), Status::ok);
    ASSERT_EQ(tracker_.update(t, c), Status::ok);
  }
  /// The confirmed track nearest to p within 0.4 m, or 0.
  int track_at(Vec2 p) const {
    int id = 0;
    double best = 0.4;
    for (int i = 0; i < tracker_.count(); ++i) {
      const PersonTrack& t = tracker_.track(i);
      if (t.confirmed() && norm(t.position - p) < best) { best = norm(t.position - p); id = t.id; }
    }
    return id;
  }
  PersonTracker& tracker() { return tracker_; }

 private:
  SensorLayout layout_;
  LegDetector detector_;
  PersonTracker tracker_;
  std::mt19937 rng_{7};
};

TEST(PersonTracker, KeepsIdentityThroughAnOcclusion) {
  Rig rig;
  test::Scene pillar;
  pillar.circles.push_back({{0.0, 1.0}, 0.3});  // hides y = 2 for about 1.3 m of the walk
  const std::vector<Walker> people{line({-3.0, 2.0}, {1.0, 0.0})};
  int before = 0, after = 0, hidden_frames = 0, coasting_frames = 0;
  for (int k = 0; k <= 60; ++k) {
    const double t = 0.1 * k;
    rig.step(t, people, pillar);
    const Vec2 p = people[0].at(t);
    if (k == 20) before = rig.track_at(p);
    if (std::fabs(p.x) < 0.3) {
      // Behind the pillar: no track can have been updated from there.
      hidden_frames += rig.track_at(p) == before ? 1 : 0;
      const PersonTrack* tr = rig.tracker().find(before);
      coasting_frames += (tr != nullptr && tr->last_update_s < t - 0.05) ? 1 : 0;
    }
    if (k == 60) after = rig.track_at(p);
  }
  ASSERT_NE(before, 0);
  EXPECT_GT(hidden_frames, 0);     // the track coasts on its prediction behind the pillar
  EXPECT_GE(coasting_frames, 4);   // ... really without measurements there
  EXPECT_EQ(after, before);
  const PersonTrack* t = rig.tracker().find(after);
  ASSERT_NE(t, nullptr);
  EXPECT_LT(norm(t->position - people[0].at(6.0)), 0.15);
  EXPECT_NEAR(t->velocity.x, 1.0, 0.25);
}

TEST(PersonTracker, PeoplePassingAndCrossingKeepTheirIdentities) {
  Rig rig;
  // Two pass each other 0.6 m apart (the nearer one hides the other), two cross in an X,
  // 0.6 s apart at the crossing point.
  const std::vector<Walker> people{line({-3.0, 2.0}, {1.0, 0.0}), line({3.0, 2.6}, {-1.0, 0.0}),
                                   line({-2.0, -4.0}, Vec2{1.0, 1.0} * (0.9 / std::sqrt(2.0))),
                                   line({2.0, -4.0}, Vec2{-1.0, 1.0} * (0.9 / std::sqrt(2.0)), 0.6)};
  std::vector<int> first(people.size(), 0);
  int switches = 0;
  for (int k = 0; k <= 60; ++k) {
    const double t = 0.1 * k;
    rig.step(t, people);
    for (std::size_t i = 0; i < people.size(); ++i) {
      const int id = rig.track_at(people[i].at(t));
      if (k == 10) first[i] = id;
      if (k > 10 && id != 0 && id != first[i]) ++switches;
    }
  }
  for (std::size_t i = 0; i < people.size(); ++i) {
    EXPECT_NE(first[i], 0) << i;
    EXPECT_EQ(rig.track_at(people[i].at(6.0)), first[i]) << "person " << i;
  }
  EXPECT_EQ(switches, 0);
}

TEST(PersonTracker, TheSteadyTrackTurnsRoundMoreSlowly) {
  // A person walking +x at 0.2 m/s for 3 s; then the measurements run back at 0.2 m/s, as when
  // a passer-by coming the other way hides half of the followed person and the detections slide
  // onto them. After 0.45 s of that, a track with the walking model has turned round; the one
  // set_steady_track() names (the crutch user) still heads forward, so the next detections of
  // the passer-by fall outside its gate sooner.
  const auto velocity_after_reversal = [](bool steady) {
    PersonTracker tr;
    tr.configure(PersonTrackerConfig{});
    PersonCandidate z;
    z.kind = CandidateKind::blob;
    const int id = tr.add_confirmed(0.0, z);
    if (steady) tr.set_steady_track(id);
    EXPECT_EQ(tr.steady_track(), steady ? id : 0);
    for (int k = 1; k <= 20; ++k) {
      z.position = {0.2 * 0.15 * k, 0.0};
      EXPECT_TRUE(tr.update_track(id, 0.15 * k, z));
    }
    for (int k = 1; k <= 3; ++k) {
      z.position = {0.6 - 0.2 * 0.15 * k, 0.0};
      EXPECT_TRUE(tr.update_track(id, 3.0 + 0.15 * k, z));
    }
    return tr.find(id)->velocity.x;
  };
  EXPECT_LT(velocity_after_reversal(false), 0.0);
  EXPECT_GT(velocity_after_reversal(true), 0.02);
  PersonTrackerConfig bad;
  bad.steady_accel_std_mps2 = 0.0;
  EXPECT_NE(check(bad).find("follow.tracker.steady_accel_std"), std::string::npos);
}

TEST(PersonTracker, ExternalMeasurementsOnlyInsideTheGate) {
  PersonTracker tr;
  tr.configure(PersonTrackerConfig{});
  PersonCandidate z;
  z.position = {1.0, 1.0};
  z.kind = CandidateKind::external;
  const int id = tr.add_confirmed(0.0, z);
  ASSERT_NE(id, 0);
  z.position = {1.05, 1.0};
  EXPECT_TRUE(tr.update_track(id, 0.1, z));
  z.position = {3.0, 1.0};  // 2 m away in 0.1 s: not this person
  EXPECT_FALSE(tr.update_track(id, 0.2, z));
  EXPECT_LT(norm(tr.find(id)->position - Vec2{1.05, 1.0}), 0.1);
  EXPECT_FALSE(tr.update_track(id + 100, 0.3, z));
  // A track without measurements dies after its timeout; ids are never reused.
  PersonCandidates none;
  EXPECT_EQ(tr.update(5.0, none), Status::ok);
  EXPECT_EQ(tr.find(id), nullptr);
  EXPECT_EQ(tr.update(4.0, none), Status::input_invalid_time);
  z.position = {0.0, 0.0};
  EXPECT_GT(tr.add_confirmed(5.0, z), id);
}

TEST(PersonTracker, AssociationIsGlobalNotGreedy) {
  // Two confirmed tracks 0.5 m apart and two detections: greedy-by-distance would give the
  // middle detection to the wrong track and leave the other unmatched; the global optimum
  // matches both.
  PersonTrackerConfig cfg;
  cfg.gate_max_distance_m = 0.6;
  PersonTracker tr;
  tr.configure(cfg);
  PersonCandidate z;
  z.kind = CandidateKind::leg_pair;
  z.position = {0.0, 0.0};
  const int a = tr.add_confirmed(0.0, z);
  z.position = {0.5, 0.0};
  const int b = tr.add_confirmed(0.0, z);
  PersonCandidates c;
  z.position = {0.3, 0.0};  // nearest to b, but a has nothing else
  c.push(z);
  z.position = {0.75, 0.0};  // only b can take it
  c.push(z);
  ASSERT_EQ(tr.update(0.01, c), Status::ok);
  ASSERT_EQ(tr.count(), 2);  // no births: both detections were used
  EXPECT_GT(tr.find(a)->position.x, 0.1);
  EXPECT_GT(tr.find(b)->position.x, 0.6);
}

TEST(FollowedPerson, LostTargetIsNeverHandedToAStranger) {
  Rig rig;
  FollowedPerson target;
  target.configure(FollowedPersonConfig{});
  // A walks along y = 1.5; stranger B follows the same line 1.2 m behind (tracked all along);
  // A vanishes at t = 3 (sits down behind something); stranger C appears at t = 4.5 far off the
  // predicted path; A reappears at t = 6.5 near where it was predicted.
  Walker a = line({-3.0, 1.5}, {0.6, 0.0});
  a.to = 3.0;
  Walker a_back = line({-3.0 + 0.6 * 3.0 + 0.3, 1.5}, {0.3, 0.0}, 6.5);
  a_back.from = 6.5;
  Walker b = line({-4.2, 1.5}, {0.6, 0.0});
  Walker c = line({1.0, -3.0}, {0.0, 0.5}, 4.5);
  c.from = 4.5;
  const std::vector<Walker> people{a, a_back, b, c};
  int designated = 0, stranger = 0;
  bool was_lost = false;
  for (int k = 0; k <= 90; ++k) {
    const double t = 0.1 * k;
    rig.step(t, people);
    if (k == 10) {
      designated = rig.track_at(a.at(t));
      stranger = rig.track_at(b.at(t));
      ASSERT_NE(designated, 0);
      ASSERT_NE(stranger, 0);
      ASSERT_TRUE(target.designate(rig.tracker(), designated, t));
    }
    if (k < 10) continue;
    const TargetState s = target.update(rig.tracker(), t);
    EXPECT_NE(target.track_id(), stranger) << "t = " << t;
    if (t > 3.0 + 1.2 && t < 6.5) {
      EXPECT_EQ(s, TargetState::lost) << "t = " << t;
      was_lost = true;
      // The last estimate is kept: near where A was last seen.
      EXPECT_LT(norm(target.estimate().position - a.at(3.0)), 0.3);
    }
    if (t > 5.0 && t < 6.5) {
      EXPECT_NE(target.track_id(), rig.track_at(c.at(t)));
    }
  }
  EXPECT_TRUE(was_lost);
  EXPECT_EQ(target.state(), TargetState::tracking);
  EXPECT_GE(target.reacquisitions(), 1);
  EXPECT_LT(norm(target.estimate().position - a_back.at(9.0)), 0.25);
}

TEST(FollowedPerson, DesignatesTheNearestConfirmedPersonBehind) {
  PersonTracker tr;
  tr.configure(PersonTrackerConfig{});
  FollowedPerson f;
  f.configure(FollowedPersonConfig{});
  PersonCandidate z;
  z.kind = CandidateKind::leg_pair;
  const Pose2 robot{1.0, 1.0, kPi / 2.0};  // facing +y: "behind" is y < 1
  z.position = {1.0, 1.8};                 // in front, nearest
  tr.add_confirmed(0.0, z);
  z.position = {1.2, -0.2};                // behind, 1.2 m
  const int far = tr.add_confirmed(0.0, z);
  z.position = {0.5, 0.3};                 // behind, 0.86 m
  const int near = tr.add_confirmed(0.0, z);
  z.position = {1.0, -5.0};                // behind, too far
  tr.add_confirmed(0.0, z);
  EXPECT_EQ(f.designate_nearest_behind(tr, robot, 0.0), near);
  EXPECT_EQ(f.state(), TargetState::tracking);
  EXPECT_TRUE(f.designate(tr, far, 0.0));
  EXPECT_EQ(f.track_id(), far);
  EXPECT_FALSE(f.designate(tr, 999, 0.0));
  EXPECT_EQ(f.track_id(), far);
  EXPECT_EQ(check(FollowedPersonConfig{}), "");
  FollowedPersonConfig bad;
  bad.reacquire_radius_max_m = 0.1;
  EXPECT_NE(check(bad).find("follow.target.reacquire_radius_max"), std::string::npos);
  PersonTrackerConfig tb;
  tb.gate_chi2 = -1.0;
  EXPECT_NE(check(tb).find("follow.tracker.gate_chi2"), std::string::npos);
  EXPECT_THROW(tr.configure(tb), InputError);
}

}  // namespace
}  // namespace walkmate
