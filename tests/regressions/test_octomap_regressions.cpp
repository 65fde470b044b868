// OctoMap priors: inputs fuzz_octomap found in LiveMap::load_octomap_file().
#include <gtest/gtest.h>

#include <string>

#include "regressions/regression_files.hpp"
#include "walkmate/core/error.hpp"
#include "walkmate/perception/live_map.hpp"

namespace walkmate {
namespace {

// The fuzzer's .bt: child flags that nest inner nodes deeper than OctoMap's 16 levels until the
// file ends. OctoMap's readBinaryNode kept recursing, on stale bytes past the end of the file,
// until the stack overflowed (AddressSanitizer: stack-overflow in readBinaryNode). The node
// stream is now walked first and the file refused with a reason.
TEST(OctomapRegression, DeepNodeStreamIsAnErrorNotAStackOverflow) {
  const std::string path = regressions::data_path("octomap", "truncated_node_stream.bt");
  LiveMap map;
  try {
    map.load_octomap_file(path);
    FAIL() << "a .bt nested beyond 16 levels loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(e.reason().find("deeper than"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(map.has_prior());
}

// A real .bt cut in the middle of its node stream: refused before OctoMap reads past the end.
TEST(OctomapRegression, TruncatedNodeStreamIsAnError) {
  const std::string whole = regressions::read_bytes(regressions::data_path("octomap", "valid_live_map.bt"));
  const auto dir = regressions::scratch_dir("octomap_truncated");
  const std::string path = (dir / "cut.bt").string();
  regressions::write_bytes(path, whole.substr(0, whole.size() / 2));
  LiveMap map;
  try {
    map.load_octomap_file(path);
    FAIL() << "a truncated .bt loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(e.reason().find("ends early"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(map.has_prior());
}

// The check must not refuse real files: one written by LiveMap::write_bt and a small .ot.
TEST(OctomapRegression, ValidFilesStillLoad) {
  for (const char* name : {"valid_live_map.bt", "valid_small.ot"}) {
    LiveMap map;
    EXPECT_NO_THROW(map.load_octomap_file(regressions::data_path("octomap", name))) << name;
    EXPECT_TRUE(map.has_prior()) << name;
  }
}

}  // namespace
}  // namespace walkmate

namespace walkmate {
namespace {

// The fuzzer's .ot: a prior whose leaves are far larger than the grid (a coarse or absurd
// resolution). project() sampled every leaf n x n times at the grid's resolution over the
// whole leaf, billions of samples: it hung (libFuzzer timeout). Now only the samples over
// the grid are visited, so projecting it into an 8 m x 8 m grid is immediate.
TEST(OctomapRegression, CoarseLeafProjectsWithoutHanging) {
  LiveMap map;
  map.configure(PerceptionConfig{}, pepper_sensor_layout());
  ASSERT_NO_THROW(map.load_octomap_file(regressions::data_path("octomap", "coarse_leaf_projection.ot")));
  OccupancyGrid grid(80, 80, 0.1, Pose2{-4.0, -4.0, 0.0});
  map.project(grid);  // the test's CTest timeout catches a hang
  EXPECT_EQ(grid.width(), 80);
}

}  // namespace
}  // namespace walkmate

namespace walkmate {
namespace {

// A header whose "data" line is the end of the file: the check's own first version took
// tellg() == -1 as the stream's offset (UBSan: unsigned offset overflowed, found by
// fuzz_octomap). An empty node stream is refused as truncated.
TEST(OctomapRegression, HeaderEndingAtDataIsTruncated) {
  const auto dir = regressions::scratch_dir("octomap_header_only");
  const std::string path = (dir / "header_only.bt").string();
  regressions::write_bytes(path, "# Octomap OcTree binary file\nid OcTree\nsize 1\nres 0.1\ndata");
  LiveMap map;
  try {
    map.load_octomap_file(path);
    FAIL() << "a .bt without nodes loaded";
  } catch (const InputError& e) {
    EXPECT_NE(e.reason().find("ends early"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace walkmate
