#include "clearance/edt.hpp"

#include <algorithm>

namespace walkmate::clearance_detail {

namespace {

// 1D lower envelope of parabolas (y - q)^2 + f[q] over the n samples of `f`; entries >= kEdtInf
// are skipped (they are not parabolas, and would break the intersection formula).
void envelope_1d(const double* f, int n, double* d, int* v, double* z) noexcept {
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[q] >= kEdtInf) continue;
    if (k < 0) {
      k = 0;
      v[0] = q;
      z[0] = -kEdtInf;
      z[1] = kEdtInf;
      continue;
    }
    double s = 0.0;
    for (;;) {
      const int p = v[k];
      s = ((f[q] + static_cast<double>(q) * q) - (f[p] + static_cast<double>(p) * p)) / (2.0 * (q - p));
      if (s <= z[k] && k > 0) {
        --k;
      } else {
        break;
      }
    }
    if (s <= z[k]) {  // k == 0 and the new parabola dominates the only one left
      v[0] = q;
      z[0] = -kEdtInf;
      z[1] = kEdtInf;
      continue;
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kEdtInf;
  }
  if (k < 0) {
    std::fill(d, d + n, kEdtInf);
    return;
  }
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (z[j + 1] < q) ++j;
    const double dq = q - v[j];
    d[q] = dq * dq + f[v[j]];
  }
}

}  // namespace

void squared_edt(const std::uint8_t* seed, int w, int h, double* out, const EdtScratchView& s) noexcept {
  // Columns: integer distance along y by a forward and a backward sweep, done row by row so the
  // inner loops run over contiguous memory (and vectorise). kEdtInf + 1 == kEdtInf in double,
  // so "no seed yet" needs no branch.
  const auto W = static_cast<std::size_t>(w);
  for (std::size_t x = 0; x < W; ++x) out[x] = seed[x] ? 0.0 : kEdtInf;
  for (int y = 1; y < h; ++y) {
    const std::size_t row = static_cast<std::size_t>(y) * W;
    const double* prev = out + row - W;
    for (std::size_t x = 0; x < W; ++x) out[row + x] = seed[row + x] ? 0.0 : prev[x] + 1.0;
  }
  for (int y = h - 2; y >= 0; --y) {
    const std::size_t row = static_cast<std::size_t>(y) * W;
    const double* next = out + row + W;
    for (std::size_t x = 0; x < W; ++x) out[row + x] = std::min(out[row + x], next[x] + 1.0);
  }
  // Squared (kEdtInf^2 stays far above kEdtInf: still "no seed" for the envelope).
  for (std::size_t i = 0, n = W * static_cast<std::size_t>(h); i < n; ++i) out[i] *= out[i];
  // Rows: exact lower envelope over the squared column distances.
  for (int y = 0; y < h; ++y) {
    double* row = out + static_cast<std::size_t>(y) * W;
    std::copy(row, row + w, s.f);
    envelope_1d(s.f, w, s.d, s.v, s.z);
    std::copy(s.d, s.d + w, row);
  }
}

}  // namespace walkmate::clearance_detail
