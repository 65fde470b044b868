// ROS map_server maps: one input holds the YAML and the image (PGM or PNG), split at the first
// "\n%%PGM%%\n" (no separator: all YAML, empty image). They are written as map.yaml and map.pgm
// in the temp folder (the reader tells a PNG by its signature, not its name) and
// load_map_server() reads them the way a robot reads a map folder.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_support.hpp"
#include "walkmate/map/occupancy_grid.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view all = walkmate::fuzz::as_text(data, size);
  constexpr std::string_view kSeparator = "\n%%PGM%%\n";
  const std::size_t cut = all.find(kSeparator);
  const std::string_view yaml = all.substr(0, cut);
  const std::string_view pgm = cut == std::string_view::npos ? std::string_view{} : all.substr(cut + kSeparator.size());
  // The YAML names its image; device files (/dev/stdin, /dev/zero) would block or never end and
  // are not what a map folder holds, so such inputs are rejected from the corpus.
  if (yaml.find("/dev") != std::string_view::npos || yaml.find("/proc") != std::string_view::npos) return -1;
  walkmate::fuzz::write_temp("map.pgm", pgm);
  const std::string path = walkmate::fuzz::write_temp("map.yaml", yaml);
  walkmate::fuzz::expect_input_error_only(path, [&] {
    walkmate::MapServerMetadata meta;
    const walkmate::OccupancyGrid g = walkmate::load_map_server(path, &meta);
    if (g.width() <= 0 || g.height() <= 0 || !(g.resolution() > 0.0)) __builtin_trap();
  });
  return 0;
}
