#pragma once
// Second-order IIR sections (direct form II transposed) and the tremor filter built from them:
// three notches spread over the 4-6 Hz band and an optional first-order low-pass
// (intent_config.hpp, FilterConfig). Designed with the bilinear transform, pre-warped at the notch frequency (RBJ
// audio-EQ cookbook), so each notch's analog prototype is (s^2 + w0^2) / (s^2 + w0 s / Q + w0^2).
// All sections have unit gain at DC; reset(v) puts a section into its steady state for input v.
#include <array>
#include <cmath>

namespace walkmate::intent::detail {

struct Biquad {
  double b0 = 1.0, b1 = 0.0, b2 = 0.0, a1 = 0.0, a2 = 0.0;
  double z1 = 0.0, z2 = 0.0;

  double step(double x) noexcept {
    const double y = b0 * x + z1;
    z1 = b1 * x - a1 * y + z2;
    z2 = b2 * x - a2 * y;
    return y;
  }
  void reset(double v) noexcept {
    z2 = b2 * v - a2 * v;
    z1 = b1 * v - a1 * v + z2;
  }
  /// |H(e^{jw})| at frequency f (Hz) for sample rate fs, for tests and design checks.
  double magnitude(double f, double fs) const noexcept {
    const double w = 2.0 * 3.14159265358979323846 * f / fs;
    const double c1 = std::cos(w), s1 = std::sin(w), c2 = std::cos(2.0 * w), s2 = std::sin(2.0 * w);
    const double nr = b0 + b1 * c1 + b2 * c2, ni = -(b1 * s1 + b2 * s2);
    const double dr = 1.0 + a1 * c1 + a2 * c2, di = -(a1 * s1 + a2 * s2);
    return std::sqrt((nr * nr + ni * ni) / (dr * dr + di * di));
  }
};

inline Biquad make_notch(double f0, double q, double fs) noexcept {
  const double w0 = 2.0 * 3.14159265358979323846 * f0 / fs;
  const double alpha = std::sin(w0) / (2.0 * q), c = std::cos(w0), a0 = 1.0 + alpha;
  Biquad b;
  b.b0 = 1.0 / a0;
  b.b1 = -2.0 * c / a0;
  b.b2 = 1.0 / a0;
  b.a1 = -2.0 * c / a0;
  b.a2 = (1.0 - alpha) / a0;
  return b;
}

/// First-order low-pass (as a degenerate biquad), bilinear with pre-warping at fc.
inline Biquad make_lowpass1(double fc, double fs) noexcept {
  const double k = std::tan(3.14159265358979323846 * fc / fs);
  Biquad b;
  b.b0 = k / (1.0 + k);
  b.b1 = b.b0;
  b.a1 = (k - 1.0) / (k + 1.0);
  return b;
}

/// Three notches over the tremor band, then an optional first-order low-pass (lowpass_hz 0 =
/// off). Rejects 4-6 Hz by > 25 dB at the defaults, low-frequency group delay about 64 ms.
class TremorFilter {
 public:
  TremorFilter() = default;
  TremorFilter(const std::array<double, 3>& notch_hz, double q, double lowpass_hz, double fs) noexcept
      : s_{make_notch(notch_hz[0], q, fs), make_notch(notch_hz[1], q, fs), make_notch(notch_hz[2], q, fs),
           lowpass_hz > 0.0 ? make_lowpass1(lowpass_hz, fs) : Biquad{}} {}
  double step(double x) noexcept {
    for (Biquad& b : s_) x = b.step(x);
    return x;
  }
  void reset(double v) noexcept {
    for (Biquad& b : s_) b.reset(v);
  }
  double magnitude(double f, double fs) const noexcept {
    double m = 1.0;
    for (const Biquad& b : s_) m *= b.magnitude(f, fs);
    return m;
  }

 private:
  std::array<Biquad, 4> s_{};  // a default Biquad is the identity
};

}  // namespace walkmate::intent::detail
