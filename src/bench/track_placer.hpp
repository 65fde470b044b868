#pragma once
// Recorded ETH/UCY walks for generated follow scenarios: the library of usable walks (5-30 m,
// classified as stopping or turning back), and their placement into a building's free space,
// rotated along a free direction and shifted so that every sample keeps room for a walker,
// with the scene's other pedestrians (the crowd) who stay out of the walls.
#include <optional>
#include <string>
#include <vector>

#include "bench/generator_rng.hpp"
#include "bench/map_space.hpp"
#include "walkmate/scenario/pedestrian_tracks.hpp"
#include "walkmate/scenario/scenario.hpp"

namespace walkmate::bench {

struct RecordedWalk {
  std::string file_name;   ///< e.g. biwi_hotel.txt
  std::string path;        ///< where the generator read it
  double frame_dt = 0.04;  ///< seconds per frame number
  long long id = 0;
  std::vector<TrackSample> samples;
  double length = 0.0;          ///< m
  double recorded_speed = 0.0;  ///< mean, m/s
  bool stops = false;           ///< stands >= 2 s somewhere inside the walk
  bool turns_back = false;      ///< ends nearer its start than 0.6 of its farthest point
};

/// Seconds per frame number of a recording: 0.04 (10 frames = 0.4 s), except biwi_eth.txt,
/// whose frames were interpolated from a 6-frame step (maps/SOURCES.md): 0.0667.
double recording_frame_dt(const std::string& file_name);

class TrackLibrary {
 public:
  /// Reads every *.txt of dir (ETH/UCY format). Throws InputError when there is none.
  explicit TrackLibrary(const std::string& dir);
  const std::string& dir() const noexcept { return dir_; }
  const std::vector<RecordedWalk>& walks() const noexcept { return walks_; }

 private:
  std::string dir_;
  std::vector<RecordedWalk> walks_;
};

enum class WalkVariant { any, stops, turns_back, passes_close };
const char* to_string(WalkVariant v) noexcept;

struct PlacedTrack {
  Pose2 robot_start;
  TrackSpec track;                 ///< file as the library names it (the caller rewrites it)
  std::optional<CrowdSpec> crowd;  ///< within_m 3, minus those who walk through walls
  double walk_time_s = 0.0;        ///< the replayed walk's duration
  std::string note;
};

/// A recorded walk of that variant placed into the map, replayed at `speed` (m/s): one of 7 m or
/// more when one fits, else one of 5 m or more. Nothing when no walk fits after 1,500 tries.
std::optional<PlacedTrack> place_track(const MapSpace& space, GeneratorRng& rng, const TrackLibrary& library,
                                       WalkVariant variant, double speed);

}  // namespace walkmate::bench
