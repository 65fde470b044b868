// Per-frame cost of follow mode's perception: leg detection, tracking, and the whole Follower
// step, on ray-cast scans (Pepper's 3 x 15 beams; a dense 720-beam ring over the recorded ETH
// hotel pavement).
#include <benchmark/benchmark.h>

#include <vector>

#include "../../tests/follow/scan_sim.hpp"
#include "walkmate/follow/follower.hpp"
#include "walkmate/scenario/pedestrian_tracks.hpp"

namespace walkmate {
namespace {

// Frames of the hotel recording around t0 as a 720-beam ring at the pavement's edge sees them.
std::vector<std::vector<float>> hotel_ring_frames(const LaserSpec& ring, const Pose2& at, int n, int* people_seen) {
  const PedestrianTracks tracks = load_pedestrian_tracks(WALKMATE_MAPS_DIR "/pedestrians/biwi_hotel.txt");
  std::vector<std::pair<ReplayedTrack, double>> people;
  for (const auto& [id, s] : tracks.by_id) {
    if (s.size() >= 2) people.emplace_back(ReplayedTrack(s, 0.04, 1.0, Pose2{}), s.front().frame * 0.04);
  }
  std::vector<std::vector<float>> frames;
  std::mt19937 rng(1);
  const auto present_at = [&](double t) {
    int c = 0;
    for (const auto& [track, off] : people) c += (t >= off && t <= off + track.end_time()) ? 1 : 0;
    return c;
  };
  // The busiest stretch of the recording: start at the second with the most people present.
  double t0 = 0.0;
  for (double t = 0.0; t < 720.0; t += 1.0) {
    if (present_at(t) > present_at(t0)) t0 = t;
  }
  int most = 0;
  for (int k = 0; k < n; ++k) {
    const double t = t0 + 0.1 * k;
    test::Scene scene;
    int present = 0;
    for (const auto& [track, off] : people) {
      if (t < off || t > off + track.end_time()) continue;
      test::add_legs(scene, track.position_at(t - off), track.velocity_at(t - off), t);
      ++present;
    }
    most = std::max(most, present);
    frames.push_back(test::cast_scan(ring, at, scene, &rng, 0.01));
  }
  *people_seen = most;
  return frames;
}

void BM_LegDetectPepper(benchmark::State& state) {
  const SensorLayout layout = pepper_sensor_layout();
  LegDetector d;
  d.configure(layout, LegDetectorConfig{});
  test::Scene scene;
  test::add_legs(scene, {-0.4, -0.9}, {0.3, 0.0}, 0.2);
  test::add_legs(scene, {1.6, 0.2}, {-0.5, 0.0}, 0.4);
  scene.walls.push_back({{-3.0, 1.5}, {5.0, 1.5}});
  std::vector<std::vector<float>> scans;
  std::vector<ScanView> views;
  for (const LaserSpec& s : layout.lasers) scans.push_back(test::cast_scan(s, Pose2{}, scene));
  for (const auto& s : scans) views.push_back(ScanView{s.data(), static_cast<int>(s.size())});
  PersonCandidates out;
  for (auto _ : state) {
    benchmark::DoNotOptimize(d.detect(Pose2{}, views.data(), 3, out));
    benchmark::DoNotOptimize(out.count);
  }
}
BENCHMARK(BM_LegDetectPepper);

void BM_DetectAndTrackHotelRing(benchmark::State& state) {
  const SensorLayout layout = test::ring_layout(static_cast<int>(state.range(0)), 10.0);
  const Pose2 at{4.2, -3.0, kPi};
  int people = 0;
  const auto frames = hotel_ring_frames(layout.lasers[0], at, 200, &people);
  LegDetector d;
  d.configure(layout, LegDetectorConfig{});
  PersonTracker tr;
  tr.configure(PersonTrackerConfig{});
  PersonCandidates out;
  double t = 0.0;
  std::size_t k = 0;
  long candidates = 0, tracks = 0, n = 0;
  for (auto _ : state) {
    // Loop the 20 s stretch; the tracker restarts so that a loop's jump is not a crowd of births.
    if (k == frames.size()) { k = 0; tr.reset(); }
    const ScanView v{frames[k].data(), static_cast<int>(frames[k].size())};
    benchmark::DoNotOptimize(d.detect(at, &v, 1, out));
    benchmark::DoNotOptimize(tr.update(t, out));
    candidates += out.count;
    tracks += tr.count();
    ++n;
    t += 0.1;
    ++k;
  }
  state.counters["people_max"] = people;
  state.counters["candidates"] = static_cast<double>(candidates) / static_cast<double>(n);
  state.counters["tracks"] = static_cast<double>(tracks) / static_cast<double>(n);
}
BENCHMARK(BM_DetectAndTrackHotelRing)->Arg(360)->Arg(720)->Arg(1440);

void BM_TrackerAtCapacity(benchmark::State& state) {
  // Worst case of the association: 24 tracks and 32 candidates, all inside each other's gates
  // (a crowd 1 m across), so the Hungarian algorithm works on the full 32 x 32 matrix.
  PersonTrackerConfig cfg;
  cfg.birth_separation_m = 0.0;
  cfg.confirm_hits = 1;
  PersonTracker tr;
  tr.configure(cfg);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  PersonCandidates c;
  PersonCandidate z;
  z.kind = CandidateKind::leg_pair;
  for (int i = 0; i < kMaxPersonTracks; ++i) {
    z.position = {u(rng), u(rng)};
    tr.add_confirmed(0.0, z);
  }
  for (int i = 0; i < kMaxPersonCandidates; ++i) {
    z.position = {u(rng), u(rng)};
    c.push(z);
  }
  double t = 0.0;
  for (auto _ : state) {
    t += 0.1;
    for (int i = 0; i < c.count; ++i) c.items[static_cast<std::size_t>(i)].position = {u(rng), u(rng)};
    benchmark::DoNotOptimize(tr.update(t, c));
  }
  state.counters["tracks"] = tr.count();
}
BENCHMARK(BM_TrackerAtCapacity);

void BM_FollowerStepPepperNewFrame(benchmark::State& state) {
  // Worst case of the 50 Hz step: every step brings new frames from all three lasers.
  const SensorLayout layout = pepper_sensor_layout();
  Follower f;
  f.configure(layout, FollowerConfig{});
  std::vector<SensorFrame> frames;
  std::mt19937 rng(2);
  for (int k = 0; k < 100; ++k) {
    const double t = 0.02 * k;
    test::Scene scene;
    test::add_legs(scene, {-0.42 + 0.3 * t, -0.91}, {0.3, 0.0}, t);
    test::add_legs(scene, {1.8, 0.6 - 0.3 * t}, {0.0, -0.3}, t);
    scene.walls.push_back({{-3.0, 2.0}, {6.0, 2.0}});
    SensorFrame s;
    test::fill_frame(s, layout, Pose2{0.3 * t, 0.0, 0.0}, scene, t, &rng, 0.01);
    frames.push_back(s);
  }
  Stamped<PersonObservation> none;
  Twist2 u;
  double base = 0.0;
  std::size_t k = 0;
  bool designated = false;
  for (auto _ : state) {
    if (k == frames.size()) {
      // Next lap: shift the stamps so that time keeps increasing.
      k = 0;
      base += 2.0;
      for (std::size_t i = 0; i < frames.size(); ++i) {
        for (auto& l : frames[i].lasers) l.stamp = base + 0.02 * static_cast<double>(i);
      }
    }
    const double t = base + 0.02 * static_cast<double>(k);
    benchmark::DoNotOptimize(f.step(t, Pose2{0.3 * 0.02 * static_cast<double>(k), 0.0, 0.0}, frames[k], none, u));
    if (!designated && k == 30) designated = f.designate_nearest_behind(Pose2{0.18, 0.0, 0.0}, t) != 0;
    ++k;
  }
  state.counters["designated"] = designated ? 1.0 : 0.0;
}
BENCHMARK(BM_FollowerStepPepperNewFrame);

}  // namespace
}  // namespace walkmate
