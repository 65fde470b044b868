// DistanceField::build reuses the field of a grid built before: the copy, and a field with a
// smaller saturation distance taken from one with a larger one, equal a fresh build exactly;
// another grid (one cell changed) is built afresh.
#include <gtest/gtest.h>

#include <random>

#include "walkmate/clearance/distance_field.hpp"

namespace walkmate {
namespace {

// A grid no other test builds: random walls in a 12 x 9 m room.
OccupancyGrid random_room(std::uint32_t seed) {
  OccupancyGrid g(240, 180, 0.05, Pose2{-3.0, 2.0, 0.0}, Cell::free);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> c(0, 239), r(0, 179), len(3, 40);
  for (int k = 0; k < 60; ++k) {
    const int c0 = c(rng), r0 = r(rng), l = len(rng);
    const bool along_x = k % 2 == 0;
    for (int i = 0; i < l; ++i) {
      const int cc = along_x ? c0 + i : c0, rr = along_x ? r0 : r0 + i;
      if (g.contains(cc, rr)) g.set(cc, rr, k % 5 == 0 ? Cell::unknown : Cell::occupied);
    }
  }
  return g;
}

void expect_same_field(const DistanceField& a, const DistanceField& b) {
  ASSERT_EQ(a.width(), b.width());
  ASSERT_EQ(a.height(), b.height());
  for (int j = 0; j <= a.height(); ++j)
    for (int i = 0; i <= a.width(); ++i) ASSERT_EQ(a.vertex_distance(i, j), b.vertex_distance(i, j)) << i << " " << j;
}

TEST(DistanceFieldReuse, ACopyOrASmallerSaturationEqualsAFreshBuild) {
  const OccupancyGrid g = random_room(7);
  DistanceField small_fresh, large, small_reused, large_again;
  small_fresh.build(g, true, 0.8);  // nothing stored for this grid yet: built
  large.build(g, true, 3.0);        // a larger saturation than stored: built
  small_reused.build(g, true, 0.8); // from the 3 m field
  large_again.build(g, true, 3.0);  // copied
  expect_same_field(small_fresh, small_reused);
  expect_same_field(large, large_again);
  EXPECT_NE(small_fresh.content_key(), 0u);
  EXPECT_EQ(large.content_key(), large_again.content_key());
  EXPECT_NE(large.content_key(), small_reused.content_key());
  // Unknown cells free: another field.
  DistanceField known_only;
  known_only.build(g, false, 3.0);
  EXPECT_NE(known_only.content_key(), large.content_key());
}

TEST(DistanceFieldReuse, AChangedGridIsBuiltAfresh) {
  OccupancyGrid g = random_room(8);
  DistanceField before;
  before.build(g, true, 2.0);
  g.set(120, 90, Cell::occupied);
  DistanceField after;
  after.build(g, true, 2.0);
  EXPECT_NE(before.content_key(), after.content_key());
  EXPECT_EQ(after.vertex_distance(120, 90), 0.0);
  EXPECT_EQ(after.vertex_distance(121, 91), 0.0);
  // update_region() leaves the built content: the key goes.
  after.update_region(g, {2.9, 6.4}, {3.1, 6.6});
  EXPECT_EQ(after.content_key(), 0u);
}

// A live overlay's grid is new each time: built without the store (FieldReuse::none) it gives the
// same distances, no key, and leaves the maps' stored fields where they were (stored, a few
// overlays pushed the map out and every controller after rebuilt it).
TEST(DistanceFieldReuse, OneOffGridsKeepOutOfTheStore) {
  const OccupancyGrid map = random_room(9);
  DistanceField first;
  first.build(map, true, 2.0);
  ASSERT_NE(first.content_key(), 0u);
  for (std::uint32_t k = 0; k < 10; ++k) {
    const OccupancyGrid overlay = random_room(100 + k);
    DistanceField once, stored;
    once.build(overlay, true, 2.0, FieldReuse::none);
    EXPECT_EQ(once.content_key(), 0u);
    if (k == 0) {
      stored.build(overlay, true, 2.0);  // the same grid through the store: the same field
      expect_same_field(once, stored);
    }
  }
  DistanceField again;
  again.build(map, true, 2.0);
  EXPECT_EQ(again.content_key(), first.content_key());  // still stored: copied, not rebuilt
  expect_same_field(first, again);
}

}  // namespace
}  // namespace walkmate
