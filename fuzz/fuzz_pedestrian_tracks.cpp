// ETH/UCY track files (maps/pedestrians): load_pedestrian_tracks() over arbitrary bytes, then a
// replay of every track (what the simulator does with them) must stay finite.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "walkmate/scenario/pedestrian_tracks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = walkmate::fuzz::write_temp("tracks.txt", data, size);
  walkmate::fuzz::expect_input_error_only(path, [&] {
    const walkmate::PedestrianTracks t = walkmate::load_pedestrian_tracks(path);
    for (const auto& [id, samples] : t.by_id) {
      (void)id;
      const walkmate::ReplayedTrack r(samples, 0.4, 1.0, walkmate::Pose2{1.0, 2.0, 0.5});
      if (r.empty()) continue;
      const double mid = 0.5 * (r.start_time() + r.end_time());
      for (const double time : {r.start_time() - 1.0, mid, r.end_time() + 1.0}) {
        if (!walkmate::is_finite(r.position_at(time)) || !walkmate::is_finite(r.velocity_at(time))) __builtin_trap();
      }
    }
  });
  return 0;
}
