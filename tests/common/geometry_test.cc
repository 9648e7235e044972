// Exact segment-in-disc lengths: the measure behind coverage reliability (eq. 4).
#include "common/geometry.h"

#include <cmath>

#include <gtest/gtest.h>

namespace skyroute {
namespace {

TEST(Geometry, GridIndexingIsRowMajorFromTheSouthWest) {
  const Grid grid(4, 3, 250.0);
  EXPECT_EQ(grid.index({0, 0}), 0);
  EXPECT_EQ(grid.index({3, 0}), 3);
  EXPECT_EQ(grid.index({1, 2}), 9);
  EXPECT_EQ(grid.cellAt(9), (Cell{1, 2}));
  EXPECT_DOUBLE_EQ(grid.center({1, 2}).x, 375.0);
  EXPECT_DOUBLE_EQ(grid.center({1, 2}).y, 625.0);
  EXPECT_FALSE(grid.contains({4, 0}));
  EXPECT_FALSE(grid.contains({0, -1}));
}

TEST(Geometry, ChordThroughTheCentre) {
  EXPECT_DOUBLE_EQ(lengthInsideDiscs({0, 0}, {10, 0}, {{{5, 0}, 2}}), 4.0);
}

TEST(Geometry, OffCentreChord) {
  // Disc at (5, 3) radius 5 cuts y = 0 where (x - 5)^2 = 16: x in [1, 9].
  EXPECT_DOUBLE_EQ(lengthInsideDiscs({0, 0}, {10, 0}, {{{5, 3}, 5}}), 8.0);
}

TEST(Geometry, OverlappingDiscsCountOnce) {
  // [1, 5] and [4, 8] overlap: 7, not 8.
  EXPECT_DOUBLE_EQ(lengthInsideDiscs({0, 0}, {10, 0}, {{{3, 0}, 2}, {{6, 0}, 2}}), 7.0);
}

TEST(Geometry, DisjointDiscsAdd) {
  EXPECT_DOUBLE_EQ(lengthInsideDiscs({0, 0}, {10, 0}, {{{7, 0}, 1}, {{2, 0}, 1}}), 4.0);
}

TEST(Geometry, DiagonalSegment) {
  EXPECT_NEAR(lengthInsideDiscs({0, 0}, {10, 10}, {{{5, 5}, 1}}), 2.0, 1e-12);
}

TEST(Geometry, SegmentStartingInsideIsClipped) {
  // Only [0, 3] of the segment lies in the disc around the origin.
  EXPECT_DOUBLE_EQ(lengthInsideDiscs({0, 0}, {10, 0}, {{{0, 0}, 3}}), 3.0);
}

TEST(Geometry, SegmentWhollyInside) {
  EXPECT_NEAR(lengthInsideDiscs({0, 0}, {3, 4}, {{{1, 1}, 100}}), 5.0, 1e-12);
}

TEST(Geometry, TangentAndMissingDiscsCountNothing) {
  EXPECT_EQ(lengthInsideDiscs({0, 0}, {10, 0}, {{{5, 1}, 1}}), 0.0);
  EXPECT_EQ(lengthInsideDiscs({0, 0}, {10, 0}, {{{5, 5}, 1}}), 0.0);
  EXPECT_EQ(lengthInsideDiscs({0, 0}, {10, 0}, {}), 0.0);
  EXPECT_EQ(lengthInsideDiscs({2, 2}, {2, 2}, {{{2, 2}, 1}}), 0.0);
}

TEST(Geometry, InsideAnyDiscIncludesTheBoundary) {
  EXPECT_TRUE(insideAnyDisc({3, 4}, {{{0, 0}, 5}}));
  EXPECT_FALSE(insideAnyDisc({3, 4.01}, {{{0, 0}, 5}}));
}

}  // namespace
}  // namespace skyroute
