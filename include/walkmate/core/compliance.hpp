#pragma once
// The study's compliance law: how far the robot goes along with the push as a function of the
// distance d (m) to the nearest known obstacle.
//   general form (eq. 4):   f(d) = A + (K - A) / (C + e^(-B (d - M)))^(1/v)
//   simplified (eq. 5):     R_c(d) = 1 / (1 + e^(-B (d - 1)))     (A=0, K=1, C=1, v=1, M=1 m)
// value() and derivative() never overflow: they are evaluated in the log domain far from M.
#include <string>

namespace walkmate {

struct ComplianceParams {
  double lower = 0.0;       ///< A: compliance far inside obstacles (lower asymptote).
  double upper = 1.0;       ///< K: compliance far from obstacles (upper asymptote when C = 1).
  double c = 1.0;           ///< C: > 0.
  double v = 1.0;           ///< v: > 0, shapes which asymptote the growth is nearer to.
  double midpoint_m = 1.0;  ///< M: distance of the steepest fall, 1 m in the study.
  double growth = 6.0;      ///< B: growth rate (1/m), > 0. The study leaves it open; 6/m takes
                            ///< R_c from 0.95 at 1.5 m to 0.05 at 0.5 m.
};

/// Empty when the parameters are valid; otherwise a message naming the parameter and value.
std::string check(const ComplianceParams& p);

class ComplianceLaw {
 public:
  /// The study's defaults (eq. 5 with B = 6/m).
  ComplianceLaw() = default;
  /// Throws std::invalid_argument with the message of check() when the parameters are invalid.
  explicit ComplianceLaw(const ComplianceParams& p);

  const ComplianceParams& params() const noexcept { return p_; }
  /// f(d). Finite for every finite d; NaN in gives NaN out.
  double value(double d) const noexcept;
  /// df/dd, >= 0 for valid parameters.
  double derivative(double d) const noexcept;

  /// The simplified form of eq. 5, for reference and tests: 1 / (1 + e^(-B (d - 1))).
  static double simplified(double d, double growth) noexcept;

 private:
  ComplianceParams p_{};
};

}  // namespace walkmate
