// Direction accuracy, detection latency and tremor rejection, measured through the body model.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "harness.hpp"

using namespace walkmate;
using namespace walkmate::intent;
using walkmate::intent::test::Harness;

namespace {
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

std::vector<double> direction_errors(ContactPoint contact, int pushes, std::uint64_t seed) {
  PatientProfile p;
  p.contact = contact;
  p.east_west = EastWest::lateral;
  p.backward = true;
  Harness h(p, {}, seed);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(-kPi, kPi), mag(8.0, 25.0);
  std::vector<double> errors;
  for (int i = 0; i < pushes; ++i) {
    const double a = angle(rng);
    const Vec2 f{mag(rng) * std::cos(a), mag(rng) * std::sin(a)};
    const IntentOutput o = h.hold(f, 1.0).back();
    errors.push_back(std::fabs(wrap_angle(std::atan2(o.push_force.y, o.push_force.x) - std::atan2(f.y, f.x))) * 180.0 / kPi);
    h.idle(0.6);
  }
  return errors;
}
}  // namespace

TEST(IntentAccuracy, DirectionErrorMedianWithin10Degrees) {
  for (ContactPoint c : {ContactPoint::back, ContactPoint::front_shoulders}) {
    const auto e = direction_errors(c, 60, 11);
    const double med = median(e);
    const double p90 = [&] {
      auto s = e;
      std::sort(s.begin(), s.end());
      return s[s.size() * 9 / 10];
    }();
    std::printf("direction error (%s): median %.2f deg, p90 %.2f deg over %zu pushes\n", to_string(c), med, p90, e.size());
    EXPECT_LE(med, 10.0) << to_string(c);
  }
}

TEST(IntentAccuracy, DetectionLatencyWithin150ms) {
  std::vector<double> latencies;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    Harness h({}, {}, seed);
    for (double f : {8.0, 12.0, 20.0}) {
      h.idle(1.5);
      ASSERT_FALSE(h.last.pushing);
      double latency = -1.0;
      for (int k = 1; k <= 50 && latency < 0.0; ++k) {
        if (h.step(h.push({f, 0.0})).pushing) latency = k * h.dt;
      }
      ASSERT_GT(latency, 0.0) << f << " N never detected";
      latencies.push_back(latency);
      std::printf("  %.0f N seed %d: %.0f ms\n", f, static_cast<int>(seed), latency * 1000.0);
      EXPECT_LE(latency, 0.150 + 1e-9) << f << " N, seed " << seed;
      h.hold({f, 0.0}, 0.5);
    }
  }
  std::printf("detection latency: median %.0f ms, max %.0f ms (8-20 N steps)\n", median(latencies) * 1000.0,
              *std::max_element(latencies.begin(), latencies.end()) * 1000.0);
}

TEST(IntentAccuracy, NoFalsePushAtRest) {
  Harness h({}, {}, 5);
  int detections = 0;
  double worst = 0.0;
  for (int k = 0; k < 50 * 60; ++k) {
    const IntentOutput& o = h.step(body::Push{});
    detections += o.pushing ? 1 : 0;
    worst = std::max(worst, o.push_magnitude);
  }
  EXPECT_EQ(detections, 0);
  EXPECT_LT(worst, 2.0);
  std::printf("rest: largest force estimate %.2f N over 60 s\n", worst);
}

TEST(IntentAccuracy, AtMostOneFalseStartIn10MinutesOfATremorAtRest) {
  // A tremor patient resting a hand on the robot without meaning to walk, for 10 minutes: a
  // 4-6 Hz oscillation of +-1.5 N on a slowly wandering 0.4-1.2 N resting load. The assisted
  // loop must not start more than once (issue 6's gate). Known limit: a resting load above the
  // adaptive threshold's floor (1.5 N) is read as a push; 1-1.8 N with a +-4.5 N tremor gave
  // 35 starts in 10 minutes.
  Harness h({}, {}, 11);
  int starts = 0;
  bool was_pushing = false;
  const double kPi2 = 2.0 * 3.14159265358979323846;
  for (int k = 0; k < 50 * 600; ++k) {
    const double t = k * 0.02;
    const double hz = 5.0 + std::sin(kPi2 * t / 37.0);  // drifts over 4-6 Hz
    const double tremor = 1.5 * std::sin(kPi2 * hz * t);
    const double lean = 0.8 + 0.4 * std::sin(kPi2 * t / 23.0);  // a resting hand, not a push
    const IntentOutput& o = h.step(h.push(Vec2{lean + tremor, 0.3 * tremor}));
    if (o.pushing && !was_pushing) ++starts;
    was_pushing = o.pushing;
  }
  EXPECT_LE(starts, 1);
  std::printf("tremor at rest: %d false start(s) in 10 minutes\n", starts);
}

TEST(IntentAccuracy, TremorIsRejected) {
  for (double hz : {4.0, 5.0, 6.0}) {
    PatientProfile p;
    p.adapt = false;
    Harness h(p, {}, 3);
    h.hold({15.0, 0.0}, 2.0);
    // 15 N with a 30 % tremor (4.5 N amplitude) for 6 s.
    double lo = 1e9, hi = -1e9, sum = 0.0;
    int n = 0, drops = 0;
    for (int k = 0; k < 300; ++k) {
      const double f = 15.0 + 4.5 * std::sin(2.0 * kPi * hz * h.t);
      const IntentOutput& o = h.step(h.push({f, 0.0}));
      if (k < 50) continue;
      lo = std::min(lo, o.u_h.vx);
      hi = std::max(hi, o.u_h.vx);
      sum += o.u_h.vx;
      ++n;
      drops += o.pushing ? 0 : 1;
    }
    const double mean = sum / n;
    // Unfiltered the speed would swing by +-30 % (the gain is linear): require < +-5 %.
    const double ripple = (hi - lo) / 2.0 / mean;
    std::printf("tremor %.0f Hz: speed %.3f m/s, ripple +-%.1f %% (input +-30 %%)\n", hz, mean, ripple * 100.0);
    EXPECT_LT(ripple, 0.05) << hz << " Hz";
    EXPECT_EQ(drops, 0);
  }
}

TEST(IntentAccuracy, EndToEndLagOfASlowPush) {
  // A push ramping 0 -> 20 N over 4 s, then held: the held part gives the estimate's gain, the
  // ramp its delay behind the true force (joint mechanics plus the tremor filter; the filter's
  // share alone is tested in TremorFilter).
  PatientProfile p;
  p.adapt = false;
  Harness h(p);
  std::vector<double> truth, est;
  for (int k = 1; k <= 300; ++k) {
    const double f = std::min(20.0, 20.0 * k / 200.0);
    truth.push_back(f);
    est.push_back(h.step(h.push({f, 0.0})).push_force.x);
  }
  const double gain = est.back() / 20.0;
  double lag = 0.0;
  int n = 0;
  for (int k = 100; k < 190; ++k) {
    lag += (gain * truth[static_cast<std::size_t>(k)] - est[static_cast<std::size_t>(k)]) / (gain * 20.0 / 4.0);
    ++n;
  }
  lag /= n;
  std::printf("end-to-end: force estimate gain %.3f, ramp lag %.0f ms\n", gain, lag * 1000.0);
  EXPECT_NEAR(gain, 1.0, 0.1);
  EXPECT_GT(lag, 0.0);
  EXPECT_LT(lag, 0.15);
}
