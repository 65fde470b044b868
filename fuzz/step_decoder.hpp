#pragma once
// Turns fuzzer bytes into control-step inputs. Most values are drawn from their plausible range
// so the fuzzer reaches the interesting paths (pushes above threshold, obstacles close by), and
// a selector lets any value become hostile (NaN, +-inf, huge, negative, denormal). Exhausted
// input reads as zeros, so every byte string is a valid (possibly short) episode.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

namespace walkmate::fuzz {

class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  bool empty() const noexcept { return pos_ >= size_; }
  std::uint8_t u8() noexcept { return pos_ < size_ ? data_[pos_++] : 0; }
  std::uint16_t u16() noexcept { return static_cast<std::uint16_t>(u8() << 8 | u8()); }
  /// In [0, 1].
  double unit() noexcept { return u16() / 65535.0; }
  double in(double lo, double hi) noexcept { return lo + (hi - lo) * unit(); }
  /// A value in [lo, hi], or (selector byte >= 240) one of the values a broken driver sends.
  double any(double lo, double hi) noexcept {
    const std::uint8_t sel = u8();
    if (sel < 240) return in(lo, hi);
    constexpr double kInf = std::numeric_limits<double>::infinity();
    constexpr double kHostile[16] = {std::numeric_limits<double>::quiet_NaN(), kInf, -kInf, 0.0, -0.0, 1e300,
                                     -1e300, std::numeric_limits<double>::denorm_min(), -1.0, 1e9, -1e9,
                                     std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest(),
                                     std::numeric_limits<double>::epsilon(), 1e-300, 123456.789};
    return kHostile[sel - 240];
  }
  /// Eight raw bytes as a double: every bit pattern, signalling NaNs included.
  double raw_double() noexcept {
    std::uint64_t bits = 0;
    for (int i = 0; i < 8; ++i) bits = bits << 8 | u8();
    double d = 0.0;
    std::memcpy(&d, &bits, sizeof d);
    return d;
  }
  bool flag() noexcept { return (u8() & 1U) != 0; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

}  // namespace walkmate::fuzz
