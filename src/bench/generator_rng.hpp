#pragma once
// The scenario generator's random numbers: splitmix64 with the conversions written out, so that
// one seed gives the same scenarios on every compiler and standard library (std::uniform_*
// distributions are not specified bit for bit).
#include <cstdint>
#include <string>
#include <vector>

namespace walkmate::bench {

class GeneratorRng {
 public:
  explicit GeneratorRng(std::uint64_t seed) : state_(seed) {}

  std::uint64_t next() noexcept {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1), 53 bits.
  double unit() noexcept { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) noexcept { return lo + (hi - lo) * unit(); }
  /// Uniform integer in [0, n) (n > 0).
  std::size_t index(std::size_t n) noexcept { return static_cast<std::size_t>(next() % n); }
  bool chance(double p) noexcept { return unit() < p; }
  template <class T>
  const T& pick(const std::vector<T>& v) noexcept {
    return v[index(v.size())];
  }

 private:
  std::uint64_t state_;
};

/// A seed for one scenario that depends only on the run's seed, the map and the scenario's
/// number: adding a map or raising --count leaves the other scenarios as they were.
inline std::uint64_t scenario_seed(std::uint64_t seed, const std::string& map_stem, std::uint64_t number) {
  std::uint64_t h = 0xCBF29CE484222325ULL;  // FNV-1a of the map's stem
  for (const char c : map_stem) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001B3ULL;
  GeneratorRng mix(seed ^ h);
  mix.next();
  GeneratorRng rng(mix.next() ^ (number * 0xD1B54A32D192ED03ULL));
  return rng.next();
}

}  // namespace walkmate::bench
