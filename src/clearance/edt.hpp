#pragma once
// Exact squared Euclidean distance transform (Felzenszwalb & Huttenlocher, "Distance Transforms
// of Sampled Functions", 2012): one 1D pass per column, then the lower envelope of parabolas per
// row. Operates on caller-owned buffers so the real-time window can reuse them (no allocation).
#include <cstdint>

namespace walkmate::clearance_detail {

/// Scratch space for one line of up to n samples (owned by the caller, reused every call).
struct EdtScratchView {
  double* f;  ///< n: one line of input squared distances
  double* d;  ///< n: one line of output
  int* v;     ///< n: parabola apexes of the lower envelope
  double* z;  ///< n + 1: envelope boundaries
};

inline constexpr double kEdtInf = 1e30;

/// Squared distance (in samples^2) from each sample of a w x h lattice (row-major) to the
/// nearest sample with seed[i] != 0; kEdtInf where there is none. Samples outside the lattice
/// are not seeds. scratch must hold w samples per line.
void squared_edt(const std::uint8_t* seed, int w, int h, double* out, const EdtScratchView& scratch) noexcept;

}  // namespace walkmate::clearance_detail
