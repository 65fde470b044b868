#pragma once
// What the leg detector hands to the person tracker: person candidates in the map frame, in a
// fixed-capacity set so that the per-frame path never allocates.
#include <array>
#include <cstdint>

#include "walkmate/core/geometry.hpp"

namespace walkmate {

/// The most person candidates one detection pass reports (nearest first when more are found).
inline constexpr int kMaxPersonCandidates = 32;

/// How a candidate was recognised; the tracker trusts the kinds differently (a pair of legs
/// pins the body's centre better than one leg, whose partner is hidden).
enum class CandidateKind : std::uint8_t {
  leg_pair = 0,    ///< two leg-sized clusters close together: the midpoint
  single_leg = 1,  ///< one leg-sized cluster (the other leg occluded, or too sparse to see)
  blob = 2,        ///< one cluster of body width (legs together, a skirt, a simulated body)
  external = 3,    ///< not from the lasers: an external tracker's observation
};
const char* to_string(CandidateKind k) noexcept;

struct PersonCandidate {
  Vec2 position;         ///< estimated centre of the person (map frame)
  double width_m = 0.0;  ///< estimated extent across the line of sight (m)
  double range_m = 0.0;  ///< distance from the sensor that saw it (m)
  CandidateKind kind = CandidateKind::single_leg;
  double confidence = 1.0;  ///< external observations: the tracker's confidence in (0, 1]
};

struct PersonCandidates {
  int count = 0;
  std::array<PersonCandidate, kMaxPersonCandidates> items{};

  void clear() noexcept { count = 0; }
  /// False (and nothing stored) when full.
  bool push(const PersonCandidate& c) noexcept {
    if (count >= kMaxPersonCandidates) return false;
    items[static_cast<std::size_t>(count++)] = c;
    return true;
  }
  const PersonCandidate& operator[](int i) const noexcept { return items[static_cast<std::size_t>(i)]; }
};

}  // namespace walkmate
