// The compliance law of the study (docs/method.md eq. 4 and 5).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "walkmate/core/compliance.hpp"

using walkmate::ComplianceLaw;
using walkmate::ComplianceParams;

TEST(Compliance, HalfAtTheMidpoint) {
  const ComplianceLaw law;
  EXPECT_NEAR(law.value(1.0), 0.5, 1e-12);
  ComplianceParams p;
  p.midpoint_m = 0.7;
  EXPECT_NEAR(ComplianceLaw(p).value(0.7), 0.5, 1e-12);
}

TEST(Compliance, LimitsAtContactAndFarAway) {
  const ComplianceLaw law;
  EXPECT_LT(law.value(0.0), 0.01);           // e^-6 / (1 + e^-6) ~ 0.0025 at contact
  EXPECT_GT(law.value(3.0), 0.99999);        // full compliance far from obstacles
  EXPECT_NEAR(law.value(-1e6), 0.0, 1e-12);  // no overflow deep inside obstacles
  EXPECT_NEAR(law.value(1e6), 1.0, 1e-12);
  EXPECT_TRUE(std::isfinite(law.derivative(-1e6)));
  EXPECT_TRUE(std::isfinite(law.derivative(1e6)));
}

TEST(Compliance, MonotoneInDistance) {
  for (double growth : {0.5, 2.0, 6.0, 20.0}) {
    ComplianceParams p;
    p.growth = growth;
    const ComplianceLaw law(p);
    double previous = law.value(-2.0);
    for (double d = -2.0; d <= 6.0; d += 0.01) {
      const double v = law.value(d);
      EXPECT_GE(v, previous) << "growth " << growth << " at d = " << d;
      EXPECT_GE(law.derivative(d), 0.0);
      previous = v;
    }
  }
}

TEST(Compliance, MatchesTheSimplifiedFormAtTheStudyDefaults) {
  for (double growth : {1.0, 4.0, 6.0, 10.0}) {
    ComplianceParams p;
    p.growth = growth;
    const ComplianceLaw law(p);
    for (double d = 0.0; d <= 4.0; d += 0.05) {
      EXPECT_NEAR(law.value(d), ComplianceLaw::simplified(d, growth), 1e-12) << "d = " << d;
    }
  }
}

TEST(Compliance, GeneralFormWithOtherParameters) {
  ComplianceParams p;
  p.lower = 0.1;
  p.upper = 0.9;
  p.c = 2.0;
  p.v = 0.5;
  p.midpoint_m = 0.8;
  p.growth = 3.0;
  const ComplianceLaw law(p);
  for (double d = 0.0; d <= 3.0; d += 0.1) {
    const double expected = 0.1 + 0.8 / std::pow(2.0 + std::exp(-3.0 * (d - 0.8)), 1.0 / 0.5);
    EXPECT_NEAR(law.value(d), expected, 1e-12);
  }
}

TEST(Compliance, DerivativeMatchesFiniteDifferences) {
  ComplianceParams p;
  p.c = 1.5;
  p.v = 2.0;
  p.growth = 5.0;
  for (const ComplianceLaw& law : {ComplianceLaw(), ComplianceLaw(p)}) {
    for (double d = -0.5; d <= 3.0; d += 0.037) {
      const double h = 1e-6;
      const double fd = (law.value(d + h) - law.value(d - h)) / (2 * h);
      EXPECT_NEAR(law.derivative(d), fd, 1e-6) << "d = " << d;
    }
  }
}

TEST(Compliance, RejectsInvalidParametersByName) {
  const auto message = [](ComplianceParams p) {
    try {
      ComplianceLaw law(p);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  ComplianceParams p;
  p.v = 0.0;
  EXPECT_NE(message(p).find("compliance.v"), std::string::npos);
  p = {};
  p.v = -1.0;
  EXPECT_NE(message(p).find("must be > 0"), std::string::npos);
  p = {};
  p.upper = -0.5;  // K < A
  EXPECT_NE(message(p).find("compliance.upper"), std::string::npos);
  p = {};
  p.growth = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(message(p).find("compliance.growth"), std::string::npos);
  p = {};
  p.midpoint_m = std::numeric_limits<double>::infinity();
  EXPECT_NE(message(p).find("compliance.midpoint_m"), std::string::npos);
  p = {};
  p.c = 0.0;
  EXPECT_NE(message(p).find("compliance.c"), std::string::npos);
  EXPECT_TRUE(walkmate::check(ComplianceParams{}).empty());
}
