// Tracking on recorded pedestrian walks (ETH BIWI "hotel", maps/pedestrians/biwi_hotel.txt):
// every recorded person gets two swinging legs, a virtual sensor standing at the pavement's edge
// ray-casts them (people hide each other), and the detector + tracker run on the scans. The
// recorded positions are the ground truth for identity switches and position error.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <map>

#include "follow/scan_sim.hpp"
#include "walkmate/follow/follower.hpp"
#include "walkmate/follow/leg_detector.hpp"
#include "walkmate/follow/person_tracker.hpp"
#include "walkmate/scenario/pedestrian_tracks.hpp"

namespace walkmate {
namespace {

struct Person {
  ReplayedTrack track;
  double offset = 0.0;  // scene time of the track's first sample
  bool present(double t) const { return t >= offset + track.start_time() && t <= offset + track.end_time(); }
  Vec2 at(double t) const { return track.position_at(t - offset); }
  Vec2 velocity(double t) const { return track.velocity_at(t - offset); }
};

std::vector<Person> load_hotel(double time_scale = 1.0, std::vector<long long>* ids = nullptr) {
  const PedestrianTracks tracks = load_pedestrian_tracks(WALKMATE_MAPS_DIR "/pedestrians/biwi_hotel.txt");
  std::vector<Person> people;
  for (const auto& [id, samples] : tracks.by_id) {
    if (samples.size() < 2) continue;
    // ETH/UCY: 10 frame numbers = 0.4 s (SOURCES.md).
    people.push_back(Person{ReplayedTrack(samples, 0.04, time_scale, Pose2{}), samples.front().frame * 0.04 * time_scale});
    if (ids != nullptr) ids->push_back(id);
  }
  return people;
}

struct Figures {
  double minutes = 0.0;          // time with at least one person evaluated
  long person_frames = 0;        // (person, scan) pairs evaluated
  long matched = 0;
  long switches = 0;
  long swaps = 0;                // switches while the old track still lived (not a fragmentation)
  double error_sum = 0.0;
  int people = 0;
  double recall() const { return person_frames > 0 ? static_cast<double>(matched) / static_cast<double>(person_frames) : 0.0; }
  double switches_per_minute() const { return minutes > 0.0 ? static_cast<double>(switches) / minutes : 0.0; }
  double mean_error() const { return matched > 0 ? error_sum / static_cast<double>(matched) : 0.0; }
};

// Runs the recording through a sensor layout at a fixed robot pose. A recorded person counts
// while within eval_range of the robot and inside the lasers' field of view (the wedges).
Figures run(const SensorLayout& layout, const Pose2& robot, double eval_range, bool in_view_only, double rate_hz) {
  const std::vector<Person> people = load_hotel();
  LegDetector detector;
  detector.configure(layout, LegDetectorConfig{});
  PersonTracker tracker;
  tracker.configure(PersonTrackerConfig{});
  std::mt19937 rng(3);
  const double noise = 0.01;
  const auto visible_wedge = [&](Vec2 p) {
    const Vec2 b = robot.inverse_transform(p);
    for (const LaserSpec& s : layout.lasers) {
      const Vec2 q = s.base_T_sensor.inverse_transform(b);
      if (std::fabs(std::atan2(q.y, q.x)) <= 0.5 * s.fov_rad && norm(q) < s.range_max_m) return true;
    }
    return false;
  };
  double t_end = 0.0;
  for (const Person& p : people) t_end = std::max(t_end, p.offset + p.track.end_time());
  std::map<std::size_t, int> matched_track;  // recorded person -> track id it was matched to
  std::map<std::size_t, bool> counted;
  Figures f;
  const double dt = 1.0 / rate_hz;
  PersonCandidates cand;
  std::vector<std::vector<float>> scans(layout.lasers.size());
  std::vector<ScanView> views(layout.lasers.size());
  for (double t = 0.0; t <= t_end; t += dt) {
    test::Scene scene;
    for (const Person& p : people) {
      if (p.present(t)) test::add_legs(scene, p.at(t), p.velocity(t), t + p.offset);
    }
    for (std::size_t i = 0; i < layout.lasers.size(); ++i) {
      scans[i] = test::cast_scan(layout.lasers[i], robot, scene, &rng, noise);
      views[i] = ScanView{scans[i].data(), static_cast<int>(scans[i].size())};
    }
    std::vector<Vec2> hints;
    for (int k = 0; k < tracker.count(); ++k) {
      if (tracker.track(k).confirmed()) hints.push_back(tracker.track(k).position_at(t));
    }
    detector.set_hints(hints.data(), static_cast<int>(hints.size()));
    EXPECT_EQ(detector.detect(robot, views.data(), static_cast<int>(views.size()), cand), Status::ok);
    EXPECT_EQ(tracker.update(t, cand), Status::ok);
    // Evaluate: keep a person's match while its track stays within 0.5 m; else take the nearest
    // free confirmed track within 0.5 m; a new id for a matched person is an identity switch.
    bool any = false;
    std::map<int, bool> taken;
    for (std::size_t i = 0; i < people.size(); ++i) {
      const Person& p = people[i];
      if (!p.present(t)) continue;
      const Vec2 truth = p.at(t);
      if (norm(truth - robot.position()) > eval_range || (in_view_only && !visible_wedge(truth))) continue;
      any = true;
      ++f.person_frames;
      if (!counted[i]) { counted[i] = true; ++f.people; }
      int id = 0;
      double best = 0.5;
      auto prev = matched_track.find(i);
      if (prev != matched_track.end()) {
        const PersonTrack* tr = tracker.find(prev->second);
        if (tr != nullptr && tr->confirmed() && norm(tr->position - truth) < 0.5 && !taken[tr->id]) { id = tr->id; best = norm(tr->position - truth); }
      }
      if (id == 0) {
        for (int k = 0; k < tracker.count(); ++k) {
          const PersonTrack& tr = tracker.track(k);
          const double d = norm(tr.position - truth);
          if (tr.confirmed() && !taken[tr.id] && d < best) { best = d; id = tr.id; }
        }
      }
      if (id == 0) continue;
      taken[id] = true;
      ++f.matched;
      f.error_sum += best;
      if (prev != matched_track.end() && prev->second != id) {
        ++f.switches;
        // The old track still exists: the person's identity went to another track although
        // its own was alive (otherwise the old track had died: a fragmentation).
        if (tracker.find(prev->second) != nullptr) ++f.swaps;
      }
      matched_track[i] = id;
    }
    if (any) f.minutes += dt / 60.0;
  }
  return f;
}

void report(const char* name, const Figures& f) {
  std::cout << name << ": " << f.people << " people, " << f.minutes << " min evaluated, recall " << f.recall()
            << ", id switches " << f.switches << " (" << f.switches_per_minute() << "/min; " << f.swaps
            << " with the old track alive), mean position error "
            << f.mean_error() << " m\n";
  ::testing::Test::RecordProperty(std::string(name) + "_switches_per_minute", std::to_string(f.switches_per_minute()));
  ::testing::Test::RecordProperty(std::string(name) + "_mean_error_m", std::to_string(f.mean_error()));
  ::testing::Test::RecordProperty(std::string(name) + "_recall", std::to_string(f.recall()));
}

TEST(RecordedWalks, DenseRingTracksTheHotelPavement) {
  // A 720-beam (0.5 deg) 360-degree scanner at the pavement's edge, 10 Hz, people within 7 m.
  const Figures f = run(test::ring_layout(720, 10.0), Pose2{4.2, -3.0, kPi}, 7.0, false, 10.0);
  report("ring720", f);
  EXPECT_GT(f.people, 250);
  EXPECT_GT(f.recall(), 0.80);
  EXPECT_LT(f.switches_per_minute(), 3.0);
  EXPECT_LT(f.mean_error(), 0.12);
}

TEST(RecordedWalks, PepperLasersTrackTheHotelPavement) {
  // Pepper standing at the pavement's edge facing across it (6.66 Hz, 3 x 15 beams, 3 m): only
  // people inside the three wedges count.
  const Figures f = run(pepper_sensor_layout(), Pose2{3.8, -3.0, kPi}, 3.0, true, 6.66);
  report("pepper", f);
  EXPECT_GT(f.people, 100);
  EXPECT_GT(f.recall(), 0.5);
  EXPECT_LT(f.switches_per_minute(), 6.0);
  EXPECT_LT(f.mean_error(), 0.2);
}

// Closed loop on Pepper: follow one recorded pedestrian of the hotel pavement, replayed at a
// fifth of its speed (a crutch user's 0.3 m/s; everybody else slowed alike), while the other
// recorded people walk past. The followed identity must never pass to one of them.
struct FollowFigures {
  double tracking_fraction = 0.0;
  double in_band_fraction = 0.0;
  double min_distance_m = 1e9;
  double max_target_error_m = 0.0;  // while tracking: estimate vs the recorded person
  double wrong_fraction = 0.0;      // of the tracked time, the estimate > 1 m off the person
  int strangers_near = 0;           // other people who came within 2 m of the followed one
  int reacquisitions = 0;
};

FollowFigures follow_recorded(long long followed_id) {
  const double scale = 5.0;
  std::vector<long long> ids;
  const std::vector<Person> people = load_hotel(scale, &ids);
  std::size_t me = 0;
  while (me < ids.size() && ids[me] != followed_id) ++me;
  EXPECT_LT(me, ids.size());
  if (me >= ids.size()) return {};
  const Person& person = people[me];
  const double t0 = person.offset + 0.05, t1 = person.offset + person.track.end_time();
  // Start at the follow place of the person's first walking direction.
  const Vec2 v0 = person.velocity(t0 + 0.5);
  const double h0 = std::atan2(v0.y, v0.x);
  const SensorLayout layout = pepper_sensor_layout();
  Follower follower;
  const FollowerConfig cfg;
  follower.configure(layout, cfg);
  test::Base base;
  base.pose = Pose2{person.at(t0).x, person.at(t0).y, h0} * Pose2{0.4, 0.9, -0.23};
  SensorFrame frame;
  std::mt19937 rng(17);
  FollowFigures f;
  std::vector<bool> near(people.size(), false);
  double next_scan = t0;
  int steps = 0, tracking = 0, in_band = 0, walking = 0, wrong = 0;
  bool designated = false;
  Twist2 u;
  for (double t = t0; t <= t1; t += 0.02) {
    if (t >= next_scan) {
      test::Scene scene;
      for (std::size_t i = 0; i < people.size(); ++i) {
        if (!people[i].present(t)) continue;
        test::add_legs(scene, people[i].at(t), people[i].velocity(t), t / scale);
        if (i != me && norm(people[i].at(t) - person.at(t)) < 2.0) near[i] = true;
      }
      test::fill_frame(frame, layout, base.pose, scene, t, &rng, 0.015);
      next_scan += 0.15;
    }
    (void)follower.step(t, base.pose, frame, Stamped<PersonObservation>{}, u);
    if (!designated && t > t0 + 0.6) {
      // The therapist points at the person: the confirmed track nearest to them.
      int id = 0;
      double best = 0.5;
      for (int k = 0; k < follower.tracker().count(); ++k) {
        const PersonTrack& tr = follower.tracker().track(k);
        if (tr.confirmed() && norm(tr.position - person.at(t)) < best) { best = norm(tr.position - person.at(t)); id = tr.id; }
      }
      designated = id != 0 && follower.designate(id, t);
    }
    base.step(u, 0.02);
    if (!designated) continue;
    ++steps;
    const double d = norm(person.at(t) - base.pose.position());
    f.min_distance_m = std::min(f.min_distance_m, d);
    if (norm(person.velocity(t)) > 0.1) {
      ++walking;
      in_band += (d >= cfg.follow.band_min_m && d <= cfg.follow.band_max_m) ? 1 : 0;
    }
    if (follower.target().state() == TargetState::tracking) {
      ++tracking;
      f.max_target_error_m = std::max(f.max_target_error_m, norm(follower.target().estimate().position - person.at(t)));
      wrong += norm(follower.target().estimate().position - person.at(t)) > 1.0 ? 1 : 0;
    }
  }
  EXPECT_TRUE(designated);
  f.tracking_fraction = steps > 0 ? static_cast<double>(tracking) / steps : 0.0;
  f.in_band_fraction = walking > 0 ? static_cast<double>(in_band) / walking : 0.0;
  f.wrong_fraction = tracking > 0 ? static_cast<double>(wrong) / tracking : 0.0;
  f.strangers_near = static_cast<int>(std::count(near.begin(), near.end(), true));
  f.reacquisitions = follower.target().reacquisitions();
  std::cout << "follow pedestrian " << followed_id << " for " << (t1 - t0) << " s: " << f.strangers_near
            << " strangers within 2 m, tracking " << f.tracking_fraction << ", in band " << f.in_band_fraction
            << ", min distance " << f.min_distance_m << " m, max target error " << f.max_target_error_m
            << " m (" << f.wrong_fraction << " of it > 1 m), re-acquisitions " << f.reacquisitions << "\n";
  return f;
}

TEST(RecordedWalks, PepperFollowsARecordedPedestrianPastOthers) {
  // Pedestrians of biwi_hotel.txt walking on their own (nobody closer than 0.8 m) with the most
  // others passing within 2 m (9-10) over walks of 11-14 m.
  for (long long id : {141LL, 203LL, 227LL, 140LL}) {
    const FollowFigures f = follow_recorded(id);
    EXPECT_GE(f.strangers_near, 8) << id;
    // Never someone else: while the target is tracked, its estimate is the followed person.
    EXPECT_LT(f.max_target_error_m, 0.5) << id;
    EXPECT_GT(f.tracking_fraction, 0.8) << id;
    EXPECT_GT(f.min_distance_m, 0.5) << id;
  }
}

TEST(RecordedWalks, PepperFollowingGroupWalkersRarelyEndsOnACompanion) {
  // Pedestrians walking in a group: a companion within 0.3-0.7 m for much of the walk, often
  // hiding them from the side laser, and others passing. With 15 beams per laser the legs of
  // two people that close can pair across them; the detector's track hints prevent most of it.
  // Known failure: pedestrian 190, whose companion's legs already merge with theirs when the
  // therapist designates (t = 0.6 s), so the designated track drifts onto the companion
  // (an external person tracker's observation, or re-designating, corrects it). Measured: walks
  // followed without ever being more than 1 m off the person, and the share of the followed
  // time spent on somebody else.
  double wrong = 0.0, tracked = 0.0;
  int clean = 0;
  for (long long id : {181LL, 190LL, 200LL, 192LL}) {
    const FollowFigures f = follow_recorded(id);
    EXPECT_GE(f.strangers_near, 8) << id;
    EXPECT_GT(f.min_distance_m, 0.5) << id;
    clean += f.max_target_error_m < 1.0 ? 1 : 0;
    wrong += f.wrong_fraction * f.tracking_fraction;
    tracked += f.tracking_fraction;
  }
  std::cout << "group walks: " << clean << " of 4 clean, " << wrong / tracked << " of the followed time on somebody else\n";
  EXPECT_GE(clean, 3);
}

}  // namespace
}  // namespace walkmate
