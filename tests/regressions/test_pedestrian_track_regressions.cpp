// ETH/UCY track files: inputs the fuzzing of load_pedestrian_tracks() found.
#include <gtest/gtest.h>

#include <string>

#include "regressions/regression_files.hpp"
#include "walkmate/core/error.hpp"
#include "walkmate/scenario/pedestrian_tracks.hpp"

namespace walkmate {
namespace {

// "780 1e300 8.46 3.59": the id is finite and whole, and casting it to long long was undefined
// behaviour (UBSan: 1e+300 is outside the range of representable values). Now an id must be
// a whole number of at most 2^53, and the message names the file, line, field and the text.
TEST(PedestrianTrackRegression, IdBeyondLongLongIsAnError) {
  const std::string path = regressions::data_path("pedestrian_tracks", "id_beyond_long_long.txt");
  try {
    (void)load_pedestrian_tracks(path);
    FAIL() << "an id of 1e300 was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.key(), "id");
    EXPECT_EQ(e.value(), "1e300");
    EXPECT_EQ(e.line(), 1);
  }
}

// The largest exact ids still load, with the id they were written with.
TEST(PedestrianTrackRegression, IdAtTwoToThe53Loads) {
  const auto dir = regressions::scratch_dir("track_id_2_53");
  regressions::write_bytes(dir / "tracks.txt", "10\t9007199254740992\t1.0\t2.0\n20\t-9007199254740992\t1.5\t2.5\n");
  const PedestrianTracks t = load_pedestrian_tracks((dir / "tracks.txt").string());
  ASSERT_EQ(t.by_id.size(), 2u);
  EXPECT_EQ(t.by_id.count(9007199254740992LL), 1u);
  EXPECT_EQ(t.by_id.count(-9007199254740992LL), 1u);
}

}  // namespace
}  // namespace walkmate
