#include "walkmate/follow/leg_detector.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "walkmate/core/error.hpp"
#include "follow/follow_fields.hpp"

namespace walkmate {

const char* to_string(CandidateKind k) noexcept {
  switch (k) {
    case CandidateKind::leg_pair: return "leg_pair";
    case CandidateKind::single_leg: return "single_leg";
    case CandidateKind::blob: return "blob";
    case CandidateKind::external: return "external";
  }
  return "unknown";
}

namespace {

constexpr float kNoReturn = std::numeric_limits<float>::infinity();
// The mean of the visible half of a circle's outline lies pi/4 of its radius in front of the
// centre (uniform in the lateral coordinate): the centre is pushed back by that much.
constexpr double kVisibleArcDepth = kPi / 4.0;
}  // namespace

std::string check(const LegDetectorConfig& c) { return schema::check_fields(c, "follow.detector"); }

void LegDetector::configure(const SensorLayout& layout, const LegDetectorConfig& config) {
  configured_ = false;
  if (const std::string e = check(config); !e.empty()) throw InputError("<config>", "follow.detector", "", e);
  if (layout.lasers.empty() || layout.lasers.size() > static_cast<std::size_t>(kMaxLasers)) {
    throw InputError("<config>", "sensors.lasers", std::to_string(layout.lasers.size()), "the leg detector needs 1 to 4 lasers");
  }
  std::size_t total = 0;
  for (std::size_t i = 0; i < layout.lasers.size(); ++i) {
    const LaserSpec& s = layout.lasers[i];
    if (s.beam_count < 1 || s.beam_count > kMaxDetectorBeams || !(s.fov_rad > 0.0) || !is_finite(s.base_T_sensor)) {
      throw InputError("<config>", "sensors.lasers[" + std::to_string(i) + "]", std::to_string(s.beam_count),
                       "beam_count must be in [1, 1440], fov > 0 and the pose finite");
    }
    total += static_cast<std::size_t>(s.beam_count);
  }
  config_ = config;
  lasers_ = layout.lasers;
  std::size_t widest = 0;
  for (const LaserSpec& s : lasers_) widest = std::max(widest, static_cast<std::size_t>(s.beam_count));
  points_.assign(widest, Vec2{});
  ranges_.assign(widest, kNoReturn);
  segments_.assign(total, LegSegment{});  // a segment has at least one beam
  used_.assign(total, false);
  owner_.assign(total, -1);
  candidates_.assign(total, PersonCandidate{});
  segment_count_ = 0;
  configured_ = true;
}

void LegDetector::set_hints(const Vec2* positions, int count) noexcept {
  hint_count_ = 0;
  for (int i = 0; i < count && hint_count_ < kMaxHints && positions != nullptr; ++i) {
    if (is_finite(positions[i])) hints_[static_cast<std::size_t>(hint_count_++)] = positions[i];
  }
}

Status LegDetector::detect(const Pose2& map_T_base, const SensorFrame& frame, double now, double timeout_s,
                           PersonCandidates& out) noexcept {
  std::array<ScanView, kMaxLasers> views{};
  bool any = false;
  const int n = std::min(static_cast<int>(lasers_.size()), kMaxLasers);
  for (int i = 0; i < n; ++i) {
    const auto& l = frame.lasers[static_cast<std::size_t>(i)];
    if (!l.fresh(now, timeout_s)) continue;
    views[static_cast<std::size_t>(i)] = ScanView{l.value.ranges.data(), l.value.beam_count};
    any = true;
  }
  if (!configured_) {
    out.clear();
    return Status::not_configured;
  }
  if (!any) {
    out.clear();
    segment_count_ = 0;
    return Status::input_stale_laser;
  }
  return detect(map_T_base, views.data(), n, out);
}

Status LegDetector::detect(const Pose2& map_T_base, const ScanView* scans, int scan_count, PersonCandidates& out) noexcept {
  out.clear();
  segment_count_ = 0;
  if (!configured_) return Status::not_configured;
  if (!is_finite(map_T_base)) return Status::input_invalid_odometry;
  if (scan_count < 0 || scan_count > static_cast<int>(lasers_.size()) || (scan_count > 0 && scans == nullptr)) {
    return Status::input_invalid_laser;
  }
  // Validate everything first so that a bad frame yields no half-made detections.
  for (int l = 0; l < scan_count; ++l) {
    const ScanView& v = scans[l];
    if (v.count == 0) continue;
    if (v.count != lasers_[static_cast<std::size_t>(l)].beam_count || v.ranges == nullptr) return Status::input_invalid_laser;
    for (int i = 0; i < v.count; ++i) {
      const float r = v.ranges[i];
      if (std::isnan(r) || r < 0.0f) return Status::input_invalid_laser;
    }
  }
  for (int l = 0; l < scan_count; ++l) {
    if (scans[l].count > 0) scan_segments(l, map_T_base, scans[l]);
  }
  pair_segments(out);
  return Status::ok;
}

void LegDetector::scan_segments(int laser, const Pose2& map_T_base, const ScanView& scan) noexcept {
  const LaserSpec& spec = lasers_[static_cast<std::size_t>(laser)];
  const Pose2 map_T_sensor = map_T_base * spec.base_T_sensor;
  const double lo = std::max(config_.min_range_m, spec.range_min_m);
  const double hi = std::min(config_.max_range_m, spec.range_max_m);
  const int n = scan.count;
  for (int i = 0; i < n; ++i) {
    const double r = static_cast<double>(scan.ranges[i]);
    const auto k = static_cast<std::size_t>(i);
    if (!(r >= lo && r < hi)) {
      ranges_[k] = kNoReturn;  // no echo, the shell, or beyond what we trust
      continue;
    }
    const double a = spec.beam_angle(i);
    ranges_[k] = static_cast<float>(r);
    points_[k] = map_T_sensor.transform(Vec2{r * std::cos(a), r * std::sin(a)});
  }
  const double beam_gap = spec.fov_rad / spec.beam_count;
  const double jump2 = config_.jump_distance_m * config_.jump_distance_m;
  const bool ring = spec.fov_rad >= 2.0 * kPi - 0.5 * beam_gap;  // beam n-1 neighbours beam 0
  const auto hit = [&](int i) { return std::isfinite(ranges_[static_cast<std::size_t>(i)]); };
  const auto joined = [&](int i, int j) {  // consecutive beams i, j on one surface
    return hit(i) && hit(j) &&
           squared_norm(points_[static_cast<std::size_t>(j)] - points_[static_cast<std::size_t>(i)]) <= jump2;
  };
  // On a full ring, start at a break so that no segment is cut at beam 0.
  int start = 0;
  if (ring) {
    start = -1;
    for (int i = 0; i < n && start < 0; ++i) {
      if (!joined((i + n - 1) % n, i)) start = i;
    }
    if (start < 0) return;  // one closed surface all around: a room, no legs
  }
  int first = -1;  // logical index in [start, start + n)
  for (int j = start; j <= start + n; ++j) {
    const int i = j % n;
    const bool here = j < start + n && hit(i);
    if (first >= 0 && !(here && joined((j - 1) % n, i))) {
      consider_segment(laser, first, j - 1, map_T_sensor, beam_gap, ring);
      first = -1;
    }
    if (here && first < 0) first = j;
  }
}

void LegDetector::consider_segment(int laser, int first, int last, const Pose2& map_T_sensor, double beam_gap,
                                   bool ring) noexcept {
  const int n = last - first + 1;
  if (n > config_.max_segment_points) return;
  const LaserSpec& spec = lasers_[static_cast<std::size_t>(laser)];
  const int beams = spec.beam_count;
  const auto at = [beams](int j) { return static_cast<std::size_t>(j % beams); };
  // Free standing: the beam just outside the segment on at least one side must see further (or
  // nothing); the other side may be an occluder in front (a person's other leg). Pieces of
  // walls have a connected or nearer surface on both sides. Beyond a scan edge we cannot tell
  // and give it the benefit of the doubt.
  const double margin = config_.background_margin_m;
  const auto side = [&](int inside, int outside, bool exists) {
    if (!exists) return 1;  // unknown: counts as free
    const double ro = static_cast<double>(ranges_[at(outside)]), ri = static_cast<double>(ranges_[at(inside)]);
    if (ro >= ri + margin) return 1;                          // background behind
    if (ro <= ri - config_.jump_distance_m) return 0;         // occluded by something in front
    return -1;                                                // a continuing surface
  };
  const int before = side(first, first - 1 + beams, ring || first > 0);
  const int after = side(last, last + 1, ring || last + 1 < beams);
  if (before < 0 || after < 0 || before + after < 1) return;
  if (ring && n >= beams) return;

  // Two tracked people touching (a passer-by brushing past the followed person) can leave one
  // continuous contour in Pepper's sparse beams. Its centre lies between them and
  // both tracks then compete for it: the nearer one drifts and takes over the other's
  // identity. Each point goes to the nearest predicted person within hint_radius_m (points near
  // none stay with their neighbours); where the owner changes, the contour is cut and each piece
  // is judged on its own.
  int piece_first = first, piece_owner = -1;
  for (int j = first; j <= last && hint_count_ >= 2; ++j) {
    const int o = nearest_hint(points_[at(j)]);
    if (o < 0 || o == piece_owner) continue;
    if (piece_owner >= 0) {
      shape_segment(laser, piece_first, j - 1, map_T_sensor, beam_gap);
      piece_first = j;
    }
    piece_owner = o;
  }
  shape_segment(laser, piece_first, last, map_T_sensor, beam_gap);
}

int LegDetector::nearest_hint(Vec2 p) const noexcept {
  int best = -1;
  double best_d2 = config_.hint_radius_m * config_.hint_radius_m;
  for (int h = 0; h < hint_count_; ++h) {
    const double d2 = squared_norm(hints_[static_cast<std::size_t>(h)] - p);
    if (d2 < best_d2) { best_d2 = d2; best = h; }
  }
  return best;
}

void LegDetector::shape_segment(int laser, int first, int last, const Pose2& map_T_sensor, double beam_gap) noexcept {
  const int n = last - first + 1;
  const int beams = lasers_[static_cast<std::size_t>(laser)].beam_count;
  const auto at = [beams](int j) { return static_cast<std::size_t>(j % beams); };
  Vec2 mean;
  double range_sum = 0.0;
  for (int j = first; j <= last; ++j) {
    mean += points_[at(j)];
    range_sum += static_cast<double>(ranges_[at(j)]);
  }
  mean = mean / n;
  const double range = range_sum / n;
  // The object reaches past the end points by less than one beam gap on each side.
  const double chord = norm(points_[at(last)] - points_[at(first)]);
  const double w_lo = chord;
  const double w_hi = chord + 2.0 * range * std::tan(beam_gap);
  bool body = false;
  double w_min = 0.0, w_max = 0.0;
  if (w_lo <= config_.leg_width_max_m && w_hi >= config_.leg_width_min_m) {
    w_min = std::max(w_lo, config_.leg_width_min_m);
    w_max = std::min(w_hi, config_.leg_width_max_m);
  } else if (w_lo <= config_.body_width_max_m && w_hi >= config_.body_width_min_m) {
    body = true;
    w_min = std::max(w_lo, config_.body_width_min_m);
    w_max = std::min(w_hi, config_.body_width_max_m);
  } else {
    return;
  }
  const double width = 0.5 * (w_min + w_max);
  const Vec2 away = normalized(mean - map_T_sensor.position());
  LegSegment& s = segments_[static_cast<std::size_t>(segment_count_++)];
  s.centre = mean + away * (kVisibleArcDepth * 0.5 * width);
  s.width_min_m = w_min;
  s.width_max_m = w_max;
  s.range_m = range;
  s.points = n;
  s.laser = laser;
  s.body_sized = body;
}

void LegDetector::pair_segments(PersonCandidates& out) noexcept {
  // Mutual nearest neighbours among leg-sized segments become pairs; a few rounds settle the
  // small numbers seen in practice and bound the cost in clutter (the rest stay single legs).
  const int n = segment_count_;
  const double pair2 = config_.pair_distance_max_m * config_.pair_distance_max_m;
  const auto at = [](int i) { return static_cast<std::size_t>(i); };
  std::fill(used_.begin(), used_.begin() + n, false);
  candidate_count_ = 0;
  const auto free_leg = [&](int j) { return !segments_[at(j)].body_sized && !used_[at(j)]; };
  // The tracked person each leg is near (-1: none within hint_radius_m).
  for (int j = 0; j < n; ++j) owner_[at(j)] = nearest_hint(segments_[at(j)].centre);
  // Legs near the same tracked person, or both near nobody. A tracked person's one visible leg
  // and a stranger's leg beside it would pair into a midpoint between them, and that midpoint
  // pulls the person's track toward the stranger.
  const auto compatible = [&](int i, int j) { return owner_[at(i)] == owner_[at(j)]; };
  const auto nearest = [&](int i, int skip, double limit2, double& d2_out) {
    int best = -1;
    for (int j = 0; j < n; ++j) {
      if (j == i || j == skip || !free_leg(j) || !compatible(i, j)) continue;
      const double d2 = squared_norm(segments_[at(j)].centre - segments_[at(i)].centre);
      if (d2 <= limit2) { limit2 = d2; best = j; }
    }
    d2_out = limit2;
    return best;
  };
  for (int round = 0; round < 3; ++round) {
    bool changed = false;
    for (int i = 0; i < n; ++i) {
      if (!free_leg(i)) continue;
      double d2 = 0.0, back2 = 0.0;
      const int j = nearest(i, -1, pair2, d2);
      if (j < 0) continue;
      // Mutual: nobody is closer to j than i is (strictly closer wins the tie for i).
      if (nearest(j, i, d2 * (1.0 - 1e-12), back2) >= 0) continue;
      const LegSegment& a = segments_[at(i)];
      const LegSegment& b = segments_[at(j)];
      PersonCandidate& c = candidates_[at(candidate_count_++)];
      c.position = (a.centre + b.centre) * 0.5;
      c.width_m = std::sqrt(d2) + 0.5 * (a.width_max_m + b.width_max_m);
      c.range_m = 0.5 * (a.range_m + b.range_m);
      c.kind = CandidateKind::leg_pair;
      used_[at(i)] = used_[at(j)] = true;
      changed = true;
    }
    if (!changed) break;
  }
  for (int i = 0; i < n; ++i) {
    if (used_[at(i)]) continue;
    const LegSegment& s = segments_[at(i)];
    PersonCandidate& c = candidates_[at(candidate_count_++)];
    c.position = s.centre;
    c.width_m = 0.5 * (s.width_min_m + s.width_max_m);
    c.range_m = s.range_m;
    c.kind = s.body_sized ? CandidateKind::blob : CandidateKind::single_leg;
  }
  // Nearest first, then as many as fit; sorting the preallocated array does not allocate.
  std::sort(candidates_.begin(), candidates_.begin() + candidate_count_,
            [](const PersonCandidate& a, const PersonCandidate& b) { return a.range_m < b.range_m; });
  for (int i = 0; i < candidate_count_ && out.push(candidates_[at(i)]); ++i) {
  }
}

}  // namespace walkmate
