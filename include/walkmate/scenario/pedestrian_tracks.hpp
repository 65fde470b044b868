#pragma once
// Recorded pedestrian walks in the ETH/UCY text format: tab-separated "frame id x y" (frame and
// id written as floats), rows sorted by frame, annotated every 10 frames.
#include <map>
#include <string>
#include <vector>

#include "walkmate/core/geometry.hpp"

namespace walkmate {

struct TrackSample {
  double frame = 0.0;
  Vec2 position;
};

struct PedestrianTracks {
  std::string file;
  /// Per pedestrian id, its samples in frame order.
  std::map<long long, std::vector<TrackSample>> by_id;
};

/// Throws InputError naming the file, line and field for malformed rows.
PedestrianTracks load_pedestrian_tracks(const std::string& path);

/// A replayed walk in scenario time: t = (frame - first_frame) * frame_dt * time_scale, and
/// positions mapped by transform (rotate by yaw, then shift). position_at() interpolates
/// linearly and holds the end points.
class ReplayedTrack {
 public:
  ReplayedTrack() = default;
  ReplayedTrack(const std::vector<TrackSample>& samples, double frame_dt, double time_scale, const Pose2& transform);
  /// Same on a clock shared by a scene's pedestrians: t = (frame - origin_frame) * frame_dt *
  /// time_scale (a crowd's members start at their own times).
  ReplayedTrack(const std::vector<TrackSample>& samples, double frame_dt, double time_scale, const Pose2& transform,
                double origin_frame);

  bool empty() const noexcept { return times_.empty(); }
  double start_time() const noexcept { return times_.empty() ? 0.0 : times_.front(); }
  double end_time() const noexcept { return times_.empty() ? 0.0 : times_.back(); }
  Vec2 position_at(double t) const noexcept;
  Vec2 velocity_at(double t) const noexcept;
  const std::vector<double>& times() const noexcept { return times_; }
  const std::vector<Vec2>& positions() const noexcept { return positions_; }

 private:
  std::vector<double> times_;
  std::vector<Vec2> positions_;
};

}  // namespace walkmate
