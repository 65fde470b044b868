// The compliance law is evaluated every control cycle (and inside the blend's constraints).
#include <benchmark/benchmark.h>

#include "walkmate/core/compliance.hpp"

static void BM_ComplianceValueAndDerivative(benchmark::State& state) {
  const walkmate::ComplianceLaw law;
  double d = 0.0;
  for (auto _ : state) {
    d = d > 3.0 ? 0.0 : d + 0.001;
    benchmark::DoNotOptimize(law.value(d));
    benchmark::DoNotOptimize(law.derivative(d));
  }
}
BENCHMARK(BM_ComplianceValueAndDerivative);
