#include "walkmate/core/compliance.hpp"

#include <cmath>
#include <stdexcept>

#include "core/core_fields.hpp"

namespace walkmate {

namespace {
// log(C + e^z) without overflow for large z.
double log_c_plus_exp(double c, double z) {
  if (z > 30.0) return z + std::log1p(c * std::exp(-z));
  return std::log(c + std::exp(z));
}

}  // namespace

std::string check(const ComplianceParams& p) { return schema::check_fields(p, "compliance"); }

ComplianceLaw::ComplianceLaw(const ComplianceParams& p) : p_(p) {
  const std::string problem = check(p);
  if (!problem.empty()) throw std::invalid_argument(problem);
}

double ComplianceLaw::value(double d) const noexcept {
  const double z = -p_.growth * (d - p_.midpoint_m);
  // (C + e^z)^(-1/v) = exp(-log(C + e^z) / v)
  const double scale = std::exp(-log_c_plus_exp(p_.c, z) / p_.v);
  return p_.lower + (p_.upper - p_.lower) * scale;
}

double ComplianceLaw::derivative(double d) const noexcept {
  // d/dd (C + E)^(-1/v) with E = e^z, z = -B (d - M):  (B / v) E (C + E)^(-1/v - 1)
  const double z = -p_.growth * (d - p_.midpoint_m);
  const double log_g = log_c_plus_exp(p_.c, z);
  const double log_term = std::log(p_.growth / p_.v) + z - (1.0 / p_.v + 1.0) * log_g;
  return (p_.upper - p_.lower) * std::exp(log_term);
}

double ComplianceLaw::simplified(double d, double growth) noexcept {
  return 1.0 / (1.0 + std::exp(-growth * (d - 1.0)));
}

}  // namespace walkmate
