#include "walkmate/core/compliance.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace walkmate {

namespace {
// log(C + e^z) without overflow for large z.
double log_c_plus_exp(double c, double z) {
  if (z > 30.0) return z + std::log1p(c * std::exp(-z));
  return std::log(c + std::exp(z));
}

std::string bad(const char* name, double value, const char* rule) {
  std::ostringstream s;
  s << "compliance." << name << " = " << value << ": " << rule;
  return s.str();
}
}  // namespace

std::string check(const ComplianceParams& p) {
  const struct {
    const char* name;
    double value;
  } all[] = {{"lower", p.lower}, {"upper", p.upper}, {"c", p.c},
             {"v", p.v},         {"midpoint_m", p.midpoint_m}, {"growth", p.growth}};
  for (const auto& f : all) {
    if (!std::isfinite(f.value)) return bad(f.name, f.value, "must be a finite number");
  }
  if (p.v <= 0.0) return bad("v", p.v, "must be > 0");
  if (p.c <= 0.0) return bad("c", p.c, "must be > 0");
  if (p.growth <= 0.0) return bad("growth", p.growth, "must be > 0 (compliance must rise with distance)");
  if (p.upper < p.lower) return bad("upper", p.upper, "must be >= lower (K >= A)");
  return {};
}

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
