#include "walkmate/scenario/pedestrian_tracks.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "walkmate/core/error.hpp"

namespace walkmate {

PedestrianTracks load_pedestrian_tracks(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "", "cannot open the pedestrian track file");
  PedestrianTracks out;
  out.file = path;
  std::string line;
  int line_no = 0;
  static const char* kFields[] = {"frame", "id", "x", "y"};
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream s(line);
    double v[4];
    std::string tokens[4];
    for (int i = 0; i < 4; ++i) {
      std::string& tok = tokens[i];
      if (!(s >> tok)) throw InputError(path, kFields[i], "", "missing column (expected frame id x y)", line_no);
      char* end = nullptr;
      v[i] = std::strtod(tok.c_str(), &end);
      if (*end != '\0' || !std::isfinite(v[i])) throw InputError(path, kFields[i], tok, "expected a finite number", line_no);
    }
    // Ids are written as floats; beyond 2^53 they are neither exact nor (past 2^63) a long long,
    // and the cast below would be undefined behaviour (a fuzzing finding, tests/regressions).
    if (v[1] != std::floor(v[1]) || std::fabs(v[1]) > 9007199254740992.0) {
      throw InputError(path, "id", tokens[1], "expected a whole number of at most 2^53", line_no);
    }
    out.by_id[static_cast<long long>(v[1])].push_back(TrackSample{v[0], Vec2{v[2], v[3]}});
  }
  for (auto& [id, samples] : out.by_id) {
    std::stable_sort(samples.begin(), samples.end(),
                     [](const TrackSample& a, const TrackSample& b) { return a.frame < b.frame; });
  }
  return out;
}

ReplayedTrack::ReplayedTrack(const std::vector<TrackSample>& samples, double frame_dt, double time_scale,
                             const Pose2& transform)
    : ReplayedTrack(samples, frame_dt, time_scale, transform, samples.empty() ? 0.0 : samples.front().frame) {}

ReplayedTrack::ReplayedTrack(const std::vector<TrackSample>& samples, double frame_dt, double time_scale,
                             const Pose2& transform, double origin_frame) {
  if (samples.empty()) return;
  const double first = origin_frame;
  times_.reserve(samples.size());
  positions_.reserve(samples.size());
  for (const TrackSample& s : samples) {
    const double t = (s.frame - first) * frame_dt * time_scale;
    if (!times_.empty() && t <= times_.back()) continue;  // duplicate frames: keep the first
    times_.push_back(t);
    positions_.push_back(transform.transform(s.position));
  }
}

Vec2 ReplayedTrack::position_at(double t) const noexcept {
  if (times_.empty()) return {};
  if (t <= times_.front()) return positions_.front();
  if (t >= times_.back()) return positions_.back();
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  const std::size_t i = static_cast<std::size_t>(it - times_.begin());
  const double a = (t - times_[i - 1]) / (times_[i] - times_[i - 1]);
  return positions_[i - 1] + (positions_[i] - positions_[i - 1]) * a;
}

Vec2 ReplayedTrack::velocity_at(double t) const noexcept {
  if (times_.size() < 2 || t < times_.front() || t >= times_.back()) return {};
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  const std::size_t i = static_cast<std::size_t>(it - times_.begin());
  return (positions_[i] - positions_[i - 1]) / (times_[i] - times_[i - 1]);
}

}  // namespace walkmate
