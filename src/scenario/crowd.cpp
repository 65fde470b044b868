#include "walkmate/scenario/crowd.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "walkmate/core/error.hpp"

namespace walkmate {

namespace {
// Closest approach of a member to the user at the same scene time, over the user's samples.
double closest_approach(const ReplayedTrack& member, const ReplayedTrack& user) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < user.times().size(); ++i) {
    const double t = user.times()[i];
    if (t < member.start_time() || t > member.end_time()) continue;
    best = std::min(best, norm(member.position_at(t) - user.positions()[i]));
  }
  return best;
}
}  // namespace

std::vector<CrowdMember> load_crowd(const Scenario& s) {
  std::vector<CrowdMember> out;
  if (!s.crowd) return out;
  const CrowdSpec& c = *s.crowd;
  const PedestrianTracks tracks = load_pedestrian_tracks(c.path);
  for (const long long id : c.exclude) {
    if (!tracks.by_id.count(id)) {
      throw InputError(s.file, "crowd.exclude", std::to_string(id), "no pedestrian with this id in " + c.file);
    }
  }
  // The scene clock: the user's first frame when the user walks a track of this file, so the
  // crowd and the user move together as recorded.
  const bool same_file = s.user.track && s.user.track->path == c.path;
  double origin = std::numeric_limits<double>::infinity();
  if (c.start_frame) {
    origin = *c.start_frame;
  } else if (same_file && tracks.by_id.count(s.user.track->id)) {
    origin = tracks.by_id.at(s.user.track->id).front().frame;
  } else {
    for (const auto& [id, samples] : tracks.by_id) origin = std::min(origin, samples.front().frame);
  }
  std::optional<ReplayedTrack> user;
  if (same_file && tracks.by_id.count(s.user.track->id)) {
    user = ReplayedTrack(tracks.by_id.at(s.user.track->id), c.frame_dt, c.time_scale, c.transform, origin);
  }
  if (c.within_m && !user) {
    throw InputError(s.file, "crowd.within_m", std::to_string(*c.within_m),
                     "needs the user to walk a recorded track of the crowd's file");
  }
  std::vector<std::pair<double, CrowdMember>> kept;
  for (const auto& [id, samples] : tracks.by_id) {
    if (same_file && id == s.user.track->id) continue;
    if (std::find(c.exclude.begin(), c.exclude.end(), id) != c.exclude.end()) continue;
    ReplayedTrack track(samples, c.frame_dt, c.time_scale, c.transform, origin);
    if (track.times().size() < 2 || track.end_time() <= 0.0) continue;  // gone before the scene starts
    const double approach = user ? closest_approach(track, *user) : 0.0;
    if (c.within_m && !(approach <= *c.within_m)) continue;
    kept.push_back({approach, CrowdMember{id, std::move(track)}});
  }
  if (c.max_people && kept.size() > static_cast<std::size_t>(*c.max_people)) {
    std::stable_sort(kept.begin(), kept.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    kept.resize(static_cast<std::size_t>(*c.max_people));
  }
  for (auto& k : kept) out.push_back(std::move(k.second));
  std::sort(out.begin(), out.end(), [](const CrowdMember& a, const CrowdMember& b) { return a.id < b.id; });
  if (out.empty()) throw InputError(s.file, "crowd", c.file, "selects nobody (every pedestrian was left out)");
  return out;
}

}  // namespace walkmate
