// OctoMap priors: LiveMap::load_octomap_file() over arbitrary bytes, as a .bt (binary) file or,
// when the first byte is odd, as a .ot (full) file; the rest of the input is the file. A prior
// that loads is then projected into a fixed 8 m x 8 m grid, as the planner would use it.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "walkmate/perception/live_map.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const bool full = (data[0] & 1U) != 0;
  const std::string path = walkmate::fuzz::write_temp(full ? "prior.ot" : "prior.bt", data + 1, size - 1);
  static walkmate::LiveMap* map = [] {
    auto* m = new walkmate::LiveMap();  // kept for the process: configure() is the costly part
    m->configure(walkmate::PerceptionConfig{}, walkmate::pepper_sensor_layout());
    return m;
  }();
  map->clear_prior();
  walkmate::fuzz::expect_input_error_only(path, [&] {
    map->load_octomap_file(path);
    walkmate::OccupancyGrid grid(80, 80, 0.1, walkmate::Pose2{-4.0, -4.0, 0.0});
    map->project(grid);
  });
  return 0;
}
