// Missions drawn at random: on the hand map (3 x 3 cells of 100 m, (1, 1) no-fly) every
// mission joins free cells at least min_trip_m apart, the same stream gives the same
// missions, missions drawn apart avoid the cells given, and a draw that cannot be placed
// gives fewer.
#include "common/mission_draw.h"

#include <gtest/gtest.h>

#include "tests/test_scenarios.h"

namespace skyroute {
namespace {

TEST(MissionDraw, FreeCellsAtLeastTheTripApartTheSameForTheSameStream) {
  const Scenario s = test::handScenario("no_fly: [[1, 1]]\n");
  MissionDraw draw;
  draw.count = 6;
  draw.min_trip_m = 200.0;
  draw.id_prefix = "T";
  Rng a(7, "test"), b(7, "test");
  const std::vector<Mission> missions = drawMissions(s, draw, a);
  ASSERT_EQ(missions.size(), 6u);
  EXPECT_EQ(missions[0].id, "T1");
  EXPECT_EQ(missions[5].id, "T6");
  for (const Mission& m : missions) {
    EXPECT_FALSE(isNoFlyCell(s, m.start)) << m.id;
    EXPECT_FALSE(isNoFlyCell(s, m.goal)) << m.id;
    EXPECT_GE(distance(s.grid.center(m.start), s.grid.center(m.goal)), 200.0) << m.id;
  }
  const std::vector<Mission> again = drawMissions(s, draw, b);
  for (std::size_t i = 0; i < missions.size(); ++i) {
    EXPECT_EQ(again[i].start, missions[i].start);
    EXPECT_EQ(again[i].goal, missions[i].goal);
  }
}

// Every cell but the two corners (0, 0) and (2, 2) avoided: each mission joins them, one
// way or the other. With a trip longer than the map's diagonal (283 m) none can be placed.
TEST(MissionDraw, AvoidedCellsAreNeverTakeOffsOrDestinations) {
  const Scenario s = test::handScenario();
  MissionDraw draw;
  draw.count = 4;
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x)
      if (!(x == y && x != 1)) draw.avoid.push_back({x, y});
  Rng rng(1, "test");
  const std::vector<Mission> missions = drawMissions(s, draw, rng);
  ASSERT_EQ(missions.size(), 4u);
  for (const Mission& m : missions) {
    EXPECT_TRUE((m.start == Cell{0, 0} && m.goal == Cell{2, 2}) ||
                (m.start == Cell{2, 2} && m.goal == Cell{0, 0}))
        << m.start.x << "," << m.start.y;
  }
  EXPECT_EQ(missionCells(missions).size(), 8u);
  EXPECT_EQ(missionCells(missions)[1], missions[0].goal);
  draw.avoid.clear();
  draw.min_trip_m = 300.0;
  EXPECT_TRUE(drawMissions(s, draw, rng).empty());
}

}  // namespace
}  // namespace skyroute
