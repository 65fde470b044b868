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
