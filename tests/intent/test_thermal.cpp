// A heavy leaner warms the knee: the estimator reports it warm and asks for less load before
// Pepper's own protection (temperature status 2) cuts in. It reports; the one thermal guard that
// slows and stops the robot is the safety layer's (tests/controller/test_one_guard_per_hazard.cpp).
#include <gtest/gtest.h>

#include <cstdio>

#include "harness.hpp"

using namespace walkmate;
using namespace walkmate::intent;
using walkmate::intent::test::Harness;

TEST(ThermalWatch, HeavyLeanerGetsWarnedBeforeStatus2) {
  Harness h({}, {}, 2);
  double t_warn = -1.0, t_load = -1.0, t_status1 = -1.0, t_status2 = -1.0;
  // The spec's heavy_leaner: pushes 2-3 times harder and leans its weight on the robot.
  for (int k = 0; k < 50 * 1800 && t_status2 < 0.0; ++k) {
    const IntentOutput& o = h.step(h.push({45.0, 0.0}, 40.0));
    const int st = h.robot.temperature_status(JointId::knee_pitch);
    if (t_warn < 0.0 && h.saw(IntentEventType::thermal_warning)) t_warn = h.t;
    if (t_load < 0.0 && o.ask_less_load) t_load = h.t;
    if (t_status1 < 0.0 && st >= 1) t_status1 = h.t;
    if (st >= 2) t_status2 = h.t;
  }
  std::printf("heavy leaner: reduce-load %.0f s, warning %.0f s, status 1 %.0f s, status 2 %.0f s\n", t_load, t_warn,
              t_status1, t_status2);
  ASSERT_GT(t_status2, 0.0) << "the knee never reached status 2 in 30 min";
  ASSERT_GT(t_warn, 0.0);
  EXPECT_LT(t_warn, t_status1);  // warned even before Pepper's first stage
  EXPECT_LT(t_load, t_warn);     // the load warning comes first, from the current alone
  EXPECT_TRUE(h.saw(IntentEventType::reduce_load));
  // At status 2 Pepper forbids moves: the estimator reports it (the safety layer stops).
  const IntentOutput o = h.step(h.push({45.0, 0.0}, 40.0));
  EXPECT_EQ(o.thermal, ThermalState::critical);
  EXPECT_NE(o.status, Status::thermal_stop);
  EXPECT_TRUE(h.saw(IntentEventType::thermal_critical));
}

TEST(ThermalWatch, NormalWalkingNeverWarns) {
  Harness h({}, {}, 2);
  for (int k = 0; k < 50 * 900; ++k) {
    h.step(h.push({(k / 400) % 4 == 3 ? 0.0 : 15.0, 0.0}));  // 15 N pushes with rests
  }
  EXPECT_FALSE(h.saw(IntentEventType::thermal_warning));
  EXPECT_FALSE(h.saw(IntentEventType::reduce_load));
  EXPECT_EQ(h.last.thermal, ThermalState::normal);
  std::printf("normal walking 15 min: knee %.1f deg C\n", h.last.knee_temperature);
}
