// Routes as a ground station flies them: turn points, no-fly crossings, and the metrics
// along legs, with values worked out by hand on the 3 x 3 hand scenario.
#include <cmath>

#include <gtest/gtest.h>

#include "mission/route.h"
#include "tests/mission/mission_test_util.h"
#include "tests/test_scenarios.h"

namespace skyroute {
namespace {

TEST(Route, StraightRunsBecomeOneLegAndTurnsAreWaypoints) {
  const Grid grid(4, 4, 100);
  const std::vector<Cell> path = {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {3, 2}, {3, 3}};
  const std::vector<Point> points = turnPoints(grid, path);
  ASSERT_EQ(points.size(), 5u);  // (0,0), the turn at (2,0), at (2,1), at (3,2), (3,3)
  EXPECT_EQ(points[1].x, 250.0);
  EXPECT_EQ(points[1].y, 50.0);
  EXPECT_EQ(points[4].y, 350.0);
}

TEST(Route, ALegCrossesANoFlyCellThroughItsInsideNotAtACorner) {
  const Scenario s = test::handScenario("no_fly: [[1, 1]]\n");  // x and y in 100..200
  const std::vector<char> no_fly = noFlyFlags(s);
  EXPECT_TRUE(crossesNoFly(s, no_fly, {50, 150}, {250, 150}));
  EXPECT_TRUE(crossesNoFly(s, no_fly, {50, 50}, {250, 250}));
  EXPECT_FALSE(crossesNoFly(s, no_fly, {50, 150}, {150, 250}));  // past the corner (100, 200)
  EXPECT_FALSE(crossesNoFly(s, no_fly, {50, 50}, {250, 50}));    // along row 0
  EXPECT_FALSE(crossesNoFly(s, no_fly, {0, 100}, {300, 100}));   // along the cell's edge
}

TEST(Route, CoverageAndTheLongestStretchOutsideAreMeasuredAcrossLegs) {
  const Scenario s = test::handScenario();  // site A at (50, 50), reliable within 100 m
  const auto model = makeChannelModel(s);
  // East to (250, 50): inside up to x = 150, then 100 m outside; north to (250, 250):
  // 200 m more outside, one stretch of 300 m.
  const RouteMetrics r = measureRoute(s, *model, {{50, 50}, {250, 50}, {250, 250}});
  EXPECT_DOUBLE_EQ(r.length_m, 400.0);
  EXPECT_DOUBLE_EQ(r.reliable_length_m, 100.0);
  EXPECT_DOUBLE_EQ(r.longest_outside_m, 300.0);
  ASSERT_EQ(r.legs.size(), 2u);
  EXPECT_DOUBLE_EQ(r.legs[0].coverageReliability(), 0.5);
  EXPECT_EQ(r.legs[0].serving_site, 0);
  EXPECT_EQ(r.mobility.handovers, 0);  // one site
  EXPECT_FALSE(r.legs[0].crosses_no_fly);
}

TEST(Route, NoFlyCellsBecomeFewRectangles) {
  Scenario s = test::handScenario();
  s.no_fly = {{0, 1}, {1, 1}, {0, 2}, {1, 2}, {2, 0}};
  const auto rectangles = noFlyRectangles(s);
  ASSERT_EQ(rectangles.size(), 2u);
  // (2, 0) alone; then columns 0-1 of rows 1-2 as one rectangle, counter-clockwise.
  EXPECT_EQ(rectangles[0][0].x, 200.0);
  EXPECT_EQ(rectangles[0][2].y, 100.0);
  EXPECT_EQ(rectangles[1][0].y, 100.0);
  EXPECT_EQ(rectangles[1][1].x, 200.0);
  EXPECT_EQ(rectangles[1][2].y, 300.0);
}

TEST(MissionDocument, HoldsTheTurnsOnTheEarthAndTheMetricsOfTheRoute) {
  const MissionDocument m = test::handMission();
  ASSERT_EQ(m.waypoints.size(), 5u);  // take-off, 3 turns, destination
  EXPECT_NEAR(m.metrics.length_m, 250.0 * (4 + 3 * std::sqrt(2.0) + 2 + 5), 1e-6);
  EXPECT_EQ(m.metrics.legs.size(), 4u);
  EXPECT_EQ(m.sites.size(), 11u);
  EXPECT_EQ(m.no_fly.size(), 1u);
  EXPECT_EQ(m.reliable_zone.size(), 11u);
  EXPECT_EQ(m.reliable_zone[0].size(), 72u);
}

}  // namespace
}  // namespace skyroute
