#pragma once
// Lines of bits (a grid's rows, or its columns) with kLinePad zero bits before and after each
// line: jump point search reads any 64 consecutive cells of a line, starting up to 64 cells
// outside it, with two word loads and no bounds check.
#include <cstddef>
#include <cstdint>

namespace walkmate::planning_detail {

constexpr int kLinePad = 64;

/// Words per line of `length` cells: the padding on both sides, and one word more, which a
/// window starting at the last padded position reads.
constexpr std::size_t line_words(int length) noexcept {
  return static_cast<std::size_t>(length + 2 * kLinePad + 63) / 64 + 1;
}

/// Bit `pos` of a line (-kLinePad <= pos < length + kLinePad).
inline bool line_bit(const std::uint64_t* line, int pos) noexcept {
  const int b = pos + kLinePad;
  return ((line[b >> 6] >> (b & 63)) & 1u) != 0;
}

inline void set_line_bit(std::uint64_t* line, int pos, bool value) noexcept {
  const int b = pos + kLinePad;
  const std::uint64_t m = std::uint64_t{1} << (b & 63);
  line[b >> 6] = value ? (line[b >> 6] | m) : (line[b >> 6] & ~m);
}

/// Bits pos .. pos + 63 of a line, bit k = cell pos + k (-kLinePad <= pos <= length).
inline std::uint64_t line_window(const std::uint64_t* line, int pos) noexcept {
  const int b = pos + kLinePad, w = b >> 6, s = b & 63;
  // (x << 1) << (63 - s) is x << (64 - s) for s = 1..63, and 0 for s = 0 (no shift by 64).
  return (line[w] >> s) | ((line[w + 1] << 1) << (63 - s));
}

}  // namespace walkmate::planning_detail
