// A downstream program that only knows the installed package: it must compile against the
// public headers alone and run the compliance law from the installed shared library.
#include <walkmate/core/compliance.hpp>
#include <walkmate/core/status.hpp>

#include <cmath>
#include <cstdio>

int main() {
  walkmate::ComplianceLaw law;  // the study's defaults: R_c(1 m) = 0.5
  const double at_midpoint = law.value(1.0);
  std::printf("R_c(1.0) = %.3f, status ok = %s\n", at_midpoint, walkmate::to_string(walkmate::Status::ok));
  return std::fabs(at_midpoint - 0.5) < 1e-12 ? 0 : 1;
}
