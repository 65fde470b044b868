// map_server maps: inputs fuzz_map_server found (the YAML and the PGM in one file, split at
// "\n%%PGM%%\n" as the harness does).
#include <gtest/gtest.h>

#include <string>

#include "regressions/regression_files.hpp"
#include "walkmate/core/error.hpp"
#include "walkmate/map/occupancy_grid.hpp"

namespace walkmate {
namespace {

// Writes the reproducer's YAML and PGM into a scratch folder; returns the YAML's path.
std::string unpack_map(const std::string& reproducer, const std::string& test) {
  const std::string bytes = regressions::read_bytes(regressions::data_path("map_server", reproducer));
  const std::string separator = "\n%%PGM%%\n";
  const auto cut = bytes.find(separator);
  EXPECT_NE(cut, std::string::npos);
  const auto dir = regressions::scratch_dir(test);
  regressions::write_bytes(dir / "map.pgm", cut == std::string::npos ? "" : bytes.substr(cut + separator.size()));
  regressions::write_bytes(dir / "map.yaml", bytes.substr(0, cut));
  return (dir / "map.yaml").string();
}

// A 20000 x 20000 16-bit header followed by no pixels made read_pgm allocate about 2.4 GB
// (pixel values and raw buffer) before noticing the file is 20 bytes long: out of memory under
// the fuzzer's 2 GB limit, std::bad_alloc on a small robot computer. Now the raster size is
// checked against the file first.
TEST(MapServerRegression, HeaderClaimingGigabytesIsTruncatedNotAllocated) {
  const std::string yaml = unpack_map("pgm_header_claims_gigabytes.bin", "pgm_gigabytes");
  try {
    (void)load_map_server(yaml);
    FAIL() << "a PGM without pixels loaded";
  } catch (const InputError& e) {
    EXPECT_NE(e.file().find("map.pgm"), std::string::npos) << e.what();
    EXPECT_EQ(e.key(), "raster");
    EXPECT_EQ(e.value(), "0 bytes");
    EXPECT_NE(e.reason().find("20000 x 20000"), std::string::npos) << e.what();
  }
}

// An `image:` name of a few hundred bytes made std::filesystem::exists throw (the file system
// refuses the name) out of load_map_server: std::terminate in the fuzzer, an uncaught
// filesystem_error for a caller. Now it is an InputError naming the key.
TEST(MapServerRegression, ImageNameTheFileSystemRefusesIsAnInputError) {
  const std::string bytes = regressions::read_bytes(regressions::data_path("map_server", "image_name_too_long.bin"));
  const auto dir = regressions::scratch_dir("image_name_too_long");
  const std::string separator = "\n%%PGM%%\n";
  const auto cut = bytes.find(separator);
  regressions::write_bytes(dir / "map.yaml", bytes.substr(0, cut));
  try {
    (void)load_map_server((dir / "map.yaml").string());
    FAIL() << "a map whose image name the file system refuses loaded";
  } catch (const InputError& e) {
    EXPECT_FALSE(std::string(e.what()).empty());
  }
}

}  // namespace
}  // namespace walkmate
