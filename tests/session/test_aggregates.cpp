// Every aggregate of the summary against a hand-made session whose answers are worked out by
// hand (times in seconds, 50 Hz cycles, each segment covering (from, to]).
#include <gtest/gtest.h>

#include "sequence.hpp"

using namespace walkmate;
using namespace walkmate::session;
using walkmate::session::test::Cycle;
using walkmate::session::test::Sequence;
using walkmate::session::test::still;
using walkmate::session::test::walking;

namespace {

const StatusTime* find(const std::vector<StatusTime>& v, const char* name) {
  for (const StatusTime& s : v) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

// The reference session (see each segment):
//   0-2    still, idle                      9-10   0.2 m/s, 20 N, R_c 0.3      (takeover 1)
//   2-2.5  0.3 m/s, 10 N, ramp (accel)      10-11  0.2 m/s, 20 N
//   2.5-6  0.3 m/s, 10 N                    11-11.5 0.2 m/s, 20 N, command 0    (takeover 2)
//   6-9    still, idle           (stop 1)   11.5-13 0.2 m/s, 20 N
//   13-13.5 still, ok, no push (too short for a stop; ends push 2)
//   13.5-15 0.2 m/s, 20 N, limited          15-17 still, obstacle_too_close, clearance 0.15 at
//                                                 15.02-15.1 (takeover 3, stop 2), knee 48.5 C
SessionSummary reference(SessionRecorder& rec) {
  rec.configure(SessionConfig{});
  Sequence seq(rec);
  seq.begin(still());
  seq.run(2.0, still());
  Cycle ramp = walking(0.3, 10.0);
  ramp.out.command.vx = 0.1;  // the acceleration limit shapes it: not a takeover
  ramp.out.active_constraint = ActiveConstraint::acceleration;
  seq.run(2.5, ramp);
  seq.run(6.0, walking(0.3, 10.0));
  seq.run(9.0, still());
  Cycle low = walking(0.2, 20.0);
  low.out.compliance = 0.3;
  low.out.obstacle_direction = Vec2{1.0, 0.0};  // ahead: the push goes toward it
  seq.run(10.0, low);
  seq.run(11.0, walking(0.2, 20.0));
  Cycle held = walking(0.2, 20.0);
  held.out.command.vx = 0.0;
  held.out.active_constraint = ActiveConstraint::obstacle_direction;
  seq.run(11.5, held);
  seq.run(13.0, walking(0.2, 20.0));
  seq.run(13.5, still(Status::ok));
  seq.run(15.0, walking(0.2, 20.0, Status::limited));
  Cycle close = still(Status::obstacle_too_close);
  close.knee_c = 48.5;
  close.out.clearance_m = 0.15;
  seq.run(15.1, close);
  close.out.clearance_m = 0.4;
  seq.run(17.0, close);
  return rec.summary();
}

}  // namespace

TEST(SessionAggregates, WalkingTimeDistanceAndSpeed) {
  SessionRecorder rec;
  const SessionSummary s = reference(rec);
  EXPECT_NEAR(s.session_time_s, 17.0, 1e-9);
  EXPECT_NEAR(s.walking_time_s, 4.0 + 4.0 + 1.5, 1e-9);
  EXPECT_NEAR(s.distance_m, 0.3 * 4.0 + 0.2 * 4.0 + 0.2 * 1.5, 1e-9);
  EXPECT_NEAR(s.mean_walking_speed_mps, 2.3 / 9.5, 1e-9);
  EXPECT_NEAR(s.max_speed_mps, 0.3, 1e-12);
  EXPECT_EQ(s.cycles, 17u * 50u + 1u);
  EXPECT_EQ(s.pauses, 0u);
}

TEST(SessionAggregates, StopsCountOnlyStillPeriodsAfterWalkingLongEnough) {
  SessionRecorder rec;
  const SessionSummary s = reference(rec);
  // 0-2 is before any walking, 13-13.5 is shorter than min_stop_s = 1 s.
  ASSERT_EQ(s.stops, 2);
  EXPECT_NEAR(s.stopped_time_s, 3.0 + 2.0, 1e-9);
  EXPECT_NEAR(s.longest_stop_s, 3.0, 1e-9);
  EXPECT_NEAR(s.mean_stop_s, 2.5, 1e-9);
  ASSERT_EQ(s.stop_episodes.size(), 2u);
  EXPECT_NEAR(s.stop_episodes[0].start_s, 6.0, 1e-9);
  EXPECT_NEAR(s.stop_episodes[0].duration_s, 3.0, 1e-9);
  EXPECT_NEAR(s.stop_episodes[0].position.x, 1.2, 1e-9);
  EXPECT_NEAR(s.stop_episodes[1].start_s, 15.0, 1e-9);
  EXPECT_NEAR(s.stop_episodes[1].position.x, 2.3, 1e-9);
}

TEST(SessionAggregates, PushesAndPushForceStatistics) {
  SessionRecorder rec;
  const SessionSummary s = reference(rec);
  // 2-6, 9-13, 13.5-15: the 0.5 s without a push is longer than merge_gap_s = 0.3 s.
  EXPECT_EQ(s.pushes, 3);
  EXPECT_NEAR(s.pushing_time_s, 9.5, 1e-9);
  EXPECT_NEAR(s.mean_push_s, 9.5 / 3.0, 1e-9);
  const double mean = (10.0 * 4.0 + 20.0 * 5.5) / 9.5;
  const double second = (100.0 * 4.0 + 400.0 * 5.5) / 9.5;
  EXPECT_NEAR(s.mean_push_force_n, mean, 1e-9);
  EXPECT_NEAR(s.push_force_std_n, std::sqrt(second - mean * mean), 1e-9);
  EXPECT_NEAR(s.max_push_force_n, 20.0, 1e-12);
  // 4 s of 10 N, 5.5 s of 20 N: the median lies in the 20 N bin, the 90th percentile too.
  EXPECT_GE(s.push_force_p50_n, 20.0);
  EXPECT_LE(s.push_force_p50_n, 20.0);  // clamped to the largest push seen
  EXPECT_NEAR(s.push_force_p90_n, 20.0, 1e-9);
}

TEST(SessionAggregates, TakeoversWithReasonsPlacesAndDurations) {
  SessionRecorder rec;
  const SessionSummary s = reference(rec);
  ASSERT_EQ(s.takeovers, 3);
  ASSERT_EQ(s.takeover_episodes.size(), 3u);
  const TakeoverEpisode& a = s.takeover_episodes[0];
  EXPECT_EQ(a.reason, TakeoverReason::low_compliance);
  EXPECT_NEAR(a.start_s, 9.0, 1e-9);
  EXPECT_NEAR(a.duration_s, 1.0, 1e-9);
  EXPECT_NEAR(a.min_compliance, 0.3, 1e-12);
  EXPECT_NEAR(a.position.x, 1.2 + 0.2 * 0.02, 1e-9);  // the pose of the first cycle in it
  const TakeoverEpisode& b = s.takeover_episodes[1];
  EXPECT_EQ(b.reason, TakeoverReason::deviation);
  EXPECT_NEAR(b.start_s, 11.0, 1e-9);
  EXPECT_NEAR(b.duration_s, 0.5, 1e-9);
  const TakeoverEpisode& c = s.takeover_episodes[2];
  EXPECT_EQ(c.reason, TakeoverReason::safety_status);
  EXPECT_NEAR(c.start_s, 15.0, 1e-9);
  EXPECT_NEAR(c.duration_s, 2.0, 1e-9);  // still open at the end: closed by summary()
  EXPECT_NEAR(s.takeover_time_s, 3.5, 1e-9);
  EXPECT_NEAR(s.mean_compliance, (16.0 + 0.3 * 1.0) / 17.0, 1e-9);
  EXPECT_EQ(s.dropped_episodes, 0u);
}

TEST(SessionAggregates, StatusSecondsSafetyStopsHeatAndClearance) {
  SessionRecorder rec;
  const SessionSummary s = reference(rec);
  const StatusTime* idle = find(s.statuses, "idle");
  const StatusTime* ok = find(s.statuses, "ok");
  const StatusTime* limited = find(s.statuses, "limited");
  const StatusTime* close = find(s.statuses, "obstacle_too_close");
  ASSERT_TRUE(idle && ok && limited && close);
  EXPECT_EQ(s.statuses.size(), 4u);
  EXPECT_NEAR(idle->seconds, 5.0, 1e-9);
  EXPECT_EQ(idle->episodes, 2);
  EXPECT_NEAR(ok->seconds, 4.0 + 4.5, 1e-9);
  EXPECT_EQ(ok->episodes, 2);
  EXPECT_NEAR(limited->seconds, 1.5, 1e-9);
  EXPECT_NEAR(close->seconds, 2.0, 1e-9);
  EXPECT_EQ(s.statuses.front().name, "ok");  // normal statuses first, by code
  ASSERT_EQ(s.safety_stops.size(), 1u);
  EXPECT_EQ(s.safety_stops[0].name, "obstacle_too_close");
  EXPECT_EQ(s.safety_stops[0].episodes, 1);
  EXPECT_TRUE(s.fault_stops.empty());
  EXPECT_EQ(s.thermal_stops, 0);
  EXPECT_EQ(s.thermal_limited, 1);
  EXPECT_NEAR(s.thermal_limited_s, 1.5, 1e-9);
  ASSERT_TRUE(s.knee_temperature_known);
  EXPECT_NEAR(s.max_knee_temperature_c, 48.5, 1e-12);
  EXPECT_NEAR(s.max_knee_temperature_t_s, 15.02, 1e-9);
  ASSERT_TRUE(s.clearance_known);
  EXPECT_NEAR(s.min_clearance_m, 0.15, 1e-12);
  EXPECT_NEAR(s.min_clearance_t_s, 15.02, 1e-9);
  EXPECT_NEAR(s.min_clearance_position.x, 2.3, 1e-9);
}

TEST(SessionAggregates, LowComplianceAlongAWallIsNotATakeover) {
  SessionRecorder rec;
  rec.configure(SessionConfig{});
  Sequence seq(rec);
  seq.begin(still());
  Cycle beside = walking(0.3, 10.0);
  beside.out.compliance = 0.1;
  beside.out.obstacle_direction = Vec2{0.0, 1.0};  // the wall is to the left, the push forward
  seq.run(5.0, beside);
  Cycle toward = beside;
  toward.out.obstacle_direction = Vec2{0.8, 0.6};  // 0.24 m/s of the push goes at it
  seq.run(6.0, toward);
  const SessionSummary s = rec.summary();
  ASSERT_EQ(s.takeovers, 1);
  EXPECT_NEAR(s.takeover_episodes[0].start_s, 5.0, 1e-9);
  EXPECT_NEAR(s.takeover_episodes[0].duration_s, 1.0, 1e-9);
  EXPECT_NEAR(s.mean_compliance, 0.1, 1e-9);
}

TEST(SessionAggregates, FlickeringSafetyStopIsOneEpisode) {
  SessionRecorder rec;
  rec.configure(SessionConfig{});
  Sequence seq(rec);
  seq.begin(still());
  // collision_predicted for 0.2 s, ok for 0.1 s, five times: one stop; then ok for 1 s and one more.
  double t = 0.0;
  for (int i = 0; i < 5; ++i) {
    seq.run(t += 0.2, still(Status::collision_predicted));
    seq.run(t += 0.1, still(Status::ok));
  }
  seq.run(t += 1.0, still(Status::ok));
  seq.run(t += 0.2, still(Status::collision_predicted));
  const SessionSummary s = rec.summary();
  ASSERT_EQ(s.safety_stops.size(), 1u);
  EXPECT_EQ(s.safety_stops[0].episodes, 2);
  EXPECT_NEAR(s.safety_stops[0].seconds, 1.2, 1e-9);
  EXPECT_EQ(s.takeovers, 2);  // the takeover episodes merge the same way
}

TEST(SessionAggregates, FlickeringPushIsOneEpisodeAndPausesAreNotSessionTime) {
  SessionRecorder rec;
  rec.configure(SessionConfig{});
  Sequence seq(rec);
  seq.begin(still());
  // 0.1 s on / 0.1 s off for 2 s: gaps below merge_gap_s.
  for (int i = 0; i < 10; ++i) {
    seq.run(0.2 * i + 0.1, walking(0.2, 8.0));
    seq.run(0.2 * i + 0.2, walking(0.2, 0.0));
  }
  seq.jump(10.0, still());  // 8 s without cycles: a pause
  seq.run(11.0, still());
  const SessionSummary s = rec.summary();
  EXPECT_EQ(s.pushes, 1);
  EXPECT_NEAR(s.pushing_time_s, 1.9, 1e-9);  // first on to last on
  EXPECT_EQ(s.pauses, 1u);
  EXPECT_NEAR(s.session_time_s, 3.0, 1e-9);
  EXPECT_NEAR(s.mean_push_force_n, 8.0, 1e-12);
  EXPECT_NEAR(s.push_force_std_n, 0.0, 1e-9);
}

TEST(SessionAggregates, ClearanceFromInputFaultsIsIgnoredAndIntentGivesHeat) {
  SessionRecorder rec;
  rec.configure(SessionConfig{});
  Sequence seq(rec);
  seq.begin(still());
  Cycle stale = still(Status::input_stale_laser);
  stale.out.clearance_m = 0.0;  // not measured this cycle
  seq.run(1.0, stale);
  intent::IntentOutput warm;
  warm.thermal = intent::ThermalState::warning;
  warm.knee_temperature = 52.0;
  warm.ask_less_load = true;
  seq.run(3.0, walking(0.2, 10.0), &warm);
  intent::IntentOutput cool;
  seq.run(4.0, walking(0.2, 10.0), &cool);
  warm.knee_temperature = 51.0;
  seq.run(4.5, walking(0.2, 10.0), &warm);
  const SessionSummary s = rec.summary();
  ASSERT_TRUE(s.clearance_known);
  EXPECT_NEAR(s.min_clearance_m, 2.0, 1e-12);
  ASSERT_EQ(s.fault_stops.size(), 1u);
  EXPECT_EQ(s.fault_stops[0].name, "input_stale_laser");
  EXPECT_NEAR(s.fault_stops[0].seconds, 1.0, 1e-9);
  EXPECT_EQ(s.thermal_warnings, 2);
  EXPECT_NEAR(s.thermal_warning_s, 2.5, 1e-9);
  EXPECT_NEAR(s.ask_less_load_s, 2.5, 1e-9);
  EXPECT_NEAR(s.max_knee_temperature_c, 52.0, 1e-12);
}

TEST(SessionAggregates, PathIsDecimatedKeepsLowestComplianceAndThinsWhenFull) {
  SessionConfig c;
  c.path_capacity = 16;
  SessionRecorder rec;
  rec.configure(c);
  Sequence seq(rec);
  seq.begin(still());
  seq.run(1.0, walking(0.25, 10.0));  // 0.25 m: points every 0.1 m
  Cycle dip = walking(0.25, 10.0);
  dip.out.compliance = 0.2;
  seq.run(1.02, dip);  // one cycle: must show on the next point
  seq.run(2.0, walking(0.25, 10.0));
  SessionSummary s = rec.summary();
  ASSERT_GE(s.path.size(), 5u);
  double lowest = 1.0;
  for (std::size_t i = 1; i < s.path.size(); ++i) {
    // The last point is the final pose, however close to the one before.
    if (i + 1 < s.path.size()) {
      EXPECT_GE(norm(s.path[i].position - s.path[i - 1].position), 0.1 - 1e-9);
    }
    lowest = std::min(lowest, s.path[i].compliance);
  }
  EXPECT_NEAR(lowest, 0.2, 1e-12);
  // 60 s at 0.25 m/s would need 150 points: the buffer thins itself and keeps both ends.
  seq.run(60.0, walking(0.25, 10.0));
  s = rec.summary();
  EXPECT_LE(s.path.size(), 16u);
  EXPECT_GT(s.path_spacing_m, 0.1);
  EXPECT_NEAR(s.path.front().position.x, 0.0, 1e-12);
  EXPECT_NEAR(s.path.back().position.x, seq.x(), 1e-9);
  EXPECT_NEAR(s.path.back().t, 60.0, 1e-9);
}

TEST(SessionAggregates, EpisodesBeyondCapacityAreCountedNotKept) {
  SessionConfig c;
  c.episode_capacity = 2;
  SessionRecorder rec;
  rec.configure(c);
  Sequence seq(rec);
  seq.begin(still());
  double t = 0.0;
  for (int i = 0; i < 5; ++i) {
    seq.run(t += 1.0, walking(0.2, 10.0));
    seq.run(t += 2.0, still(Status::bumper_latched));
  }
  const SessionSummary s = rec.summary();
  EXPECT_EQ(s.takeovers, 5);
  EXPECT_EQ(s.stops, 5);
  EXPECT_EQ(s.takeover_episodes.size(), 2u);
  EXPECT_EQ(s.stop_episodes.size(), 2u);
  EXPECT_EQ(s.status_episodes.size(), 2u);  // the bumper stops' places, like the others
  EXPECT_EQ(s.dropped_episodes, 9u);
  ASSERT_EQ(s.safety_stops.size(), 1u);
  EXPECT_EQ(s.safety_stops[0].episodes, 5);
  EXPECT_NEAR(s.safety_stops[0].seconds, 10.0, 1e-9);
}

TEST(SessionAggregates, ResetStartsAnEmptySessionAndSummaryKeepsTheLiveOneOpen) {
  SessionRecorder rec;
  reference(rec);
  rec.reset();
  Sequence seq(rec);
  seq.begin(still());
  seq.run(1.0, walking(0.2, 10.0));
  SessionSummary s = rec.summary();
  EXPECT_NEAR(s.session_time_s, 1.0, 1e-9);
  EXPECT_EQ(s.pushes, 1);
  EXPECT_EQ(s.takeovers, 0);
  seq.run(2.0, walking(0.2, 10.0));  // the push summary() closed on its copy goes on
  s = rec.summary();
  EXPECT_EQ(s.pushes, 1);
  EXPECT_NEAR(s.pushing_time_s, 2.0, 1e-9);
}

TEST(SessionConfigCheck, NamesTheKeyAndConfigureThrows) {
  SessionConfig c;
  EXPECT_EQ(c.check(), "");
  c.takeover_compliance = 1.5;
  EXPECT_EQ(c.check(), "session.takeover_compliance = 1.5: must be in [0, 1]");
  SessionRecorder rec;
  EXPECT_THROW(rec.configure(c), InputError);
  EXPECT_FALSE(rec.configured());
  c = SessionConfig{};
  c.path_capacity = 3;
  EXPECT_NE(c.check().find("session.path_capacity = 3"), std::string::npos);
}
