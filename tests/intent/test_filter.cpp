// The tremor filter: > 20 dB rejection over 4-6 Hz with <= 100 ms of lag.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "intent/biquad.hpp"
#include "walkmate/core/geometry.hpp"
#include "walkmate/intent/intent_config.hpp"

using namespace walkmate;
using namespace walkmate::intent;

namespace {
detail::TremorFilter make() {
  const FilterConfig f;
  return detail::TremorFilter(f.notch_hz, f.notch_q, f.lowpass_hz, 50.0);
}

// Steady-state amplitude of the filter's response to a unit sine (simulated, not analytic).
double simulated_gain(double hz) {
  auto f = make();
  double peak = 0.0;
  for (int k = 0; k < 50 * 20; ++k) {
    const double y = f.step(std::sin(2.0 * kPi * hz * k * 0.02));
    if (k > 50 * 10) peak = std::max(peak, std::fabs(y));
  }
  return peak;
}
}  // namespace

TEST(TremorFilter, RejectsTheTremorBand) {
  for (double hz = 4.0; hz <= 6.0 + 1e-9; hz += 0.25) {
    const double g = simulated_gain(hz);
    EXPECT_LT(g, 0.075) << hz << " Hz";  // better than -22 dB
    EXPECT_NEAR(make().magnitude(hz, 50.0), g, 0.02) << hz << " Hz";
  }
  RecordProperty("gain_5hz", std::to_string(simulated_gain(5.0)));
}

TEST(TremorFilter, PassesWalkingInput) {
  EXPECT_GT(simulated_gain(0.3), 0.97);
  EXPECT_GT(simulated_gain(1.0), 0.95);
  EXPECT_GT(simulated_gain(2.0), 0.75);
  auto f = make();
  double y = 0.0;
  for (int k = 0; k < 200; ++k) y = f.step(1.0);
  EXPECT_NEAR(y, 1.0, 1e-6);  // unit DC gain
}

TEST(TremorFilter, LagOfARampIsAtMost100ms) {
  // A ramp comes out delayed by the filter's low-frequency group delay.
  auto f = make();
  double lag = 0.0;
  for (int k = 0; k < 50 * 5; ++k) {
    const double t = k * 0.02;
    const double y = f.step(t);
    lag = t - y;
  }
  EXPECT_GT(lag, 0.05);
  EXPECT_LE(lag, 0.100);
  RecordProperty("ramp_lag_s", std::to_string(lag));
  std::printf("tremor filter: ramp lag %.1f ms, 4 Hz %.3f, 5 Hz %.3f, 6 Hz %.3f\n", lag * 1000.0,
              simulated_gain(4.0), simulated_gain(5.0), simulated_gain(6.0));
}

TEST(TremorFilter, ResetPutsItInSteadyState) {
  auto f = make();
  f.reset(3.0);
  for (int k = 0; k < 10; ++k) EXPECT_NEAR(f.step(3.0), 3.0, 1e-9);
}
