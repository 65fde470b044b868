#include "bench/track_placer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "walkmate/core/error.hpp"
#include "walkmate/scenario/crowd.hpp"

namespace walkmate::bench {

namespace {

namespace fs = std::filesystem;

constexpr double kWalkClearance = 0.5;    // every sample of the person's walk (m)
constexpr double kRobotClearance = 0.45;  // the robot's start (m)
constexpr double kCrowdRadius = 0.25;     // CrowdSpec's default body

bool classify_stop(const std::vector<TrackSample>& s, double frame_dt) {
  const std::size_t m = s.size(), edge = m / 10;
  for (std::size_t a = edge; a + edge < m; ++a) {
    for (std::size_t b = a + 1; b + edge < m; ++b) {
      if ((s[b].frame - s[a].frame) * frame_dt >= 2.0) {
        if (norm(s[b].position - s[a].position) <= 0.3) return true;
        break;
      }
    }
  }
  return false;
}

RecordedWalk make_walk(const std::string& file_name, const std::string& path, long long id,
                       const std::vector<TrackSample>& samples) {
  RecordedWalk w;
  w.file_name = file_name;
  w.path = path;
  w.frame_dt = recording_frame_dt(file_name);
  w.id = id;
  w.samples = samples;
  double farthest = 0.0;
  for (std::size_t i = 1; i < samples.size(); ++i) {
    w.length += norm(samples[i].position - samples[i - 1].position);
    farthest = std::max(farthest, norm(samples[i].position - samples.front().position));
  }
  const double t = (samples.back().frame - samples.front().frame) * w.frame_dt;
  w.recorded_speed = t > 0.0 ? w.length / t : 0.0;
  w.turns_back = farthest >= 4.0 && norm(samples.back().position - samples.front().position) < 0.6 * farthest;
  w.stops = classify_stop(samples, w.frame_dt);
  return w;
}

// The walk's main direction: to its farthest point (for one that turns back) or its end.
Vec2 chord(const RecordedWalk& w) {
  Vec2 far = w.samples.back().position;
  for (const TrackSample& s : w.samples) {
    if (norm(s.position - w.samples.front().position) > norm(far - w.samples.front().position)) far = s.position;
  }
  return far - w.samples.front().position;
}

bool walk_fits(const MapSpace& space, const std::vector<Vec2>& pts) {
  if (!space.in_main_space(pts.front())) return false;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (space.clearance(pts[i]) < kWalkClearance) return false;
    if (i > 0 && !space.segment_clear(pts[i - 1], pts[i], kWalkClearance - 0.05)) return false;
  }
  return true;
}

// Where the robot starts: ahead of the person and to one side, facing the walk.
std::optional<Pose2> robot_start(const MapSpace& space, GeneratorRng& rng, const std::vector<Vec2>& pts) {
  Vec2 ahead = pts.back();
  for (const Vec2& p : pts) {
    if (norm(p - pts.front()) >= 1.0) {
      ahead = p;
      break;
    }
  }
  const Vec2 d = normalized(ahead - pts.front());
  const double h = std::atan2(d.y, d.x);
  const double side = rng.chance(0.5) ? 1.0 : -1.0;
  for (const Vec2 offset : {Vec2{0.4, 0.9 * side}, Vec2{0.4, -0.9 * side}, Vec2{1.0, 0.0}}) {
    const Vec2 r = pts.front() + rotate(offset, h);
    if (space.clearance(r) >= kRobotClearance && space.segment_clear(pts.front(), r, 0.3)) return Pose2{r.x, r.y, h};
  }
  return std::nullopt;
}

struct CrowdChoice {
  std::optional<CrowdSpec> crowd;
  double closest_pass = 1e9;  // nearest approach of a kept member to the person (m)
};

// The scene's pedestrians within 3 m of the person, less those who walk through the building's
// walls here or walk with the person (closer than 0.5 m: one body in the simulation).
CrowdChoice choose_crowd(const MapSpace& space, const RecordedWalk& w, const TrackSpec& track, double scene_time) {
  CrowdChoice choice;
  Scenario trial;
  trial.file = w.path;
  trial.mode = ControlMode::follow;
  trial.user.track = track;
  trial.user.track->path = w.path;
  CrowdSpec spec;
  spec.file = track.file;
  spec.path = w.path;
  spec.frame_dt = track.frame_dt;
  spec.time_scale = track.time_scale;
  spec.transform = track.transform;
  spec.within_m = 3.0;
  trial.crowd = spec;
  std::vector<CrowdMember> members;
  try {
    members = load_crowd(trial);
  } catch (const InputError&) {
    return choice;  // nobody comes near
  }
  const ReplayedTrack user(w.samples, track.frame_dt, track.time_scale, track.transform);
  std::size_t kept = 0;
  for (const CrowdMember& m : members) {
    bool keep = true;
    double closest = 1e9;
    const std::vector<double>& times = m.track.times();
    for (std::size_t i = 0; i < times.size() && keep; ++i) {
      if (times[i] < 0.0 || times[i] > scene_time) continue;
      const Vec2 p = m.track.positions()[i];
      if (space.clearance(p) < kCrowdRadius) keep = false;
      if (times[i] >= user.start_time() && times[i] <= user.end_time()) {
        closest = std::min(closest, norm(p - user.position_at(times[i])));
      }
    }
    if (closest < 0.5) keep = false;
    if (keep) {
      ++kept;
      choice.closest_pass = std::min(choice.closest_pass, closest);
    } else {
      spec.exclude.push_back(m.id);
    }
  }
  if (kept > 0) choice.crowd = spec;
  return choice;
}

}  // namespace

double recording_frame_dt(const std::string& file_name) { return file_name == "biwi_eth.txt" ? 0.0667 : 0.04; }

TrackLibrary::TrackLibrary(const std::string& dir) : dir_(dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (auto it = fs::directory_iterator(dir, ec); !ec && it != fs::directory_iterator(); it.increment(ec)) {
    if (it->is_regular_file() && it->path().extension() == ".txt") files.push_back(it->path());
  }
  std::sort(files.begin(), files.end());
  for (const fs::path& f : files) {
    const PedestrianTracks tracks = load_pedestrian_tracks(f.string());
    for (const auto& [id, samples] : tracks.by_id) {
      if (samples.size() < 10) continue;
      RecordedWalk w = make_walk(f.filename().string(), f.string(), id, samples);
      if (w.length >= 5.0 && w.length <= 30.0 && w.recorded_speed > 0.2) walks_.push_back(std::move(w));
    }
  }
  if (walks_.empty()) {
    throw InputError(dir, "", "", "no recorded walks of 5-30 m in *.txt (ETH/UCY format) in this folder");
  }
}

const char* to_string(WalkVariant v) noexcept {
  switch (v) {
    case WalkVariant::any: return "any";
    case WalkVariant::stops: return "stops";
    case WalkVariant::turns_back: return "turns_back";
    case WalkVariant::passes_close: return "passes_close";
  }
  return "?";
}

std::optional<PlacedTrack> place_track(const MapSpace& space, GeneratorRng& rng, const TrackLibrary& library,
                                       WalkVariant variant, double speed) {
  std::vector<const RecordedWalk*> pool;
  for (const RecordedWalk& w : library.walks()) {
    if ((variant == WalkVariant::stops && !w.stops) || (variant == WalkVariant::turns_back && !w.turns_back)) continue;
    pool.push_back(&w);
  }
  if (pool.empty()) return std::nullopt;
  for (int attempt = 0; attempt < 1500; ++attempt) {
    // Walks of 7 m and more first; a building without that much straight room gets shorter ones.
    const double min_length = attempt < 1000 ? 7.0 : 5.0;
    const RecordedWalk* pick = pool[rng.index(pool.size())];
    for (int k = 0; k < 20 && pick->length < min_length; ++k) pick = pool[rng.index(pool.size())];
    if (pick->length < min_length) continue;
    const RecordedWalk& w = *pick;
    const Vec2 anchor = space.roomy_point(rng.index(space.roomy_count()));
    const Vec2 c = chord(w);
    const double reach = norm(c);
    // A free direction from the anchor as long as the walk's chord.
    std::vector<double> headings;
    const double phase = rng.uniform(0.0, kPi / 8.0);
    for (int k = 0; k < 16; ++k) {
      const double a = phase + k * kPi / 8.0;
      if (space.free_run(anchor, {std::cos(a), std::sin(a)}, kWalkClearance, reach) >= reach - 0.05) headings.push_back(a);
    }
    if (headings.empty()) continue;
    const double yaw = wrap_angle(rng.pick(headings) - std::atan2(c.y, c.x) + rng.uniform(-0.1, 0.1));
    const Vec2 shift = anchor - rotate(w.samples.front().position, yaw);
    const Pose2 transform{shift.x, shift.y, yaw};
    std::vector<Vec2> pts;
    for (const TrackSample& s : w.samples) pts.push_back(transform.transform(s.position));
    if (!walk_fits(space, pts)) continue;
    const std::optional<Pose2> start = robot_start(space, rng, pts);
    if (!start) continue;
    PlacedTrack placed;
    placed.robot_start = *start;
    placed.track.file = w.file_name;
    placed.track.path = w.path;
    placed.track.id = w.id;
    placed.track.frame_dt = w.frame_dt;
    placed.track.time_scale = w.recorded_speed / speed;
    placed.track.transform = transform;
    placed.walk_time_s = (w.samples.back().frame - w.samples.front().frame) * w.frame_dt * placed.track.time_scale;
    const CrowdChoice crowd = choose_crowd(space, w, placed.track, placed.walk_time_s + 30.0);
    if (variant == WalkVariant::passes_close && (!crowd.crowd || crowd.closest_pass > 1.2)) continue;
    placed.crowd = crowd.crowd;
    char line[200];
    std::snprintf(line, sizeof line, "recorded walk %s id %lld (%.1f m%s%s), replayed at %.2f m/s (time_scale %.2f)%s",
                  w.file_name.c_str(), w.id, w.length, w.stops ? ", stops on the way" : "",
                  w.turns_back ? ", turns back" : "", speed, placed.track.time_scale,
                  crowd.crowd ? (crowd.closest_pass <= 1.2 ? ", a passer-by comes within 1.2 m" : ", with its crowd")
                              : ", nobody of the scene comes near");
    placed.note = line;
    return placed;
  }
  return std::nullopt;
}

}  // namespace walkmate::bench
