// The resumable values against the whole Dijkstra (planner/shortest_path.h), their
// oracle: every state's value bit for bit, asked in a random order, on one world turned
// through the missions of the paper's fleet; a question near the destination settles a
// small part of the map; a positive move reward is refused. And the prioritised plan's
// tiled reservations against asking every reserved motion.
#include "planner/resumable_values.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cellular_channel/channel_model.h"
#include "common/state_moves.h"
#include "planner/fleet_planner.h"
#include "planner/shortest_path.h"
#include "planner/space_time_search.h"

namespace skyroute {
namespace {

struct PaperFleet {
  PaperFleet()
      : scenario(loadScenario(std::string(SKYROUTE_SOURCE_DIR) + "/scenarios/paper_fleet.yaml")),
        radio(buildRadioMap(scenario, *makeChannelModel(scenario))) {}
  Scenario scenario;
  RadioMap radio;
};

TEST(ResumableValues, EveryValueIsTheWholeDijkstrasBitForBitMissionAfterMission) {
  const PaperFleet f;
  GridWorld world(missionScenario(f.scenario, f.scenario.fleet.missions.front()), f.radio);
  ResumableValues values(world);
  std::mt19937 order(7);
  int compared = 0;
  for (const Mission& m : f.scenario.fleet.missions) {
    aimWorld(world, m);
    ASSERT_TRUE(values.aim()) << m.id;
    const std::optional<OptimalPlan> whole = solveShortestPath(world, 1.0);
    ASSERT_TRUE(whole.has_value()) << m.id;
    std::vector<int> states(static_cast<std::size_t>(world.stateCount()));
    std::iota(states.begin(), states.end(), 0);
    std::shuffle(states.begin(), states.end(), order);
    for (int s : states) {
      EXPECT_EQ(values.value(s), whole->values[static_cast<std::size_t>(s)])
          << m.id << ", state " << s;
      ++compared;
    }
  }
  EXPECT_EQ(compared, 8 * world.stateCount());
}

TEST(ResumableValues, AQuestionNearTheDestinationSettlesASmallPartOfTheMap) {
  const PaperFleet f;
  const Mission& m = f.scenario.fleet.missions.front();  // to (38, 13), in the north-east
  GridWorld world(missionScenario(f.scenario, m), f.radio);
  ResumableValues values(world);
  ASSERT_TRUE(values.aim());
  const int next_to_goal = worldState(f.scenario.grid, {37, 13, 0});
  const std::optional<OptimalPlan> whole = solveShortestPath(world, 1.0);
  EXPECT_EQ(values.value(next_to_goal), whole->values[static_cast<std::size_t>(next_to_goal)]);
  EXPECT_GT(values.settled(), 0);
  EXPECT_LT(values.settled(), world.stateCount() / 20);
  // The take-off, on the far side of the map, takes most of it.
  values.value(world.startCell());
  EXPECT_GT(values.settled(), world.stateCount() / 2);
}

TEST(ResumableValues, APositiveMoveRewardIsRefused) {
  PaperFleet f;
  f.scenario.rewards.reliable_move = 0.5;  // flying in coverage pays: not a shortest path
  GridWorld world(missionScenario(f.scenario, f.scenario.fleet.missions.front()), f.radio);
  ResumableValues values(world);
  EXPECT_FALSE(values.aim());
  EXPECT_FALSE(solveShortestPath(world, 1.0).has_value());
}

// Random routes over the paper's map and random motions asked of them, at a separation
// under a cell and one of several cells: the tiles answer as every motion asked.
TEST(Reservations, TheTiledAnswersAreThoseOfAskingEveryReservedMotion) {
  for (const double separation_m : {100.0, 700.0}) {
    PaperFleet f;
    f.scenario.fleet.separation_m = separation_m;
    const Scenario& s = f.scenario;
    std::mt19937 random(11);
    std::uniform_int_distribution<int> col(0, s.grid.cols() - 1), row(0, s.grid.rows() - 1);
    Reservations reserved(s, s.grid.cellSize() / s.speed_mps);
    std::vector<Motion> every;
    for (int r = 0; r < 30; ++r) {
      TimedRoute route;
      route.arrived = r % 2 == 0;
      route.departure_s = 10.0 * r;
      Cell at{col(random), row(random), 0};
      double t = route.departure_s + 80.0 / 3.0;
      for (int k = 0; k < 40; ++k) {
        route.steps.push_back({at, t});
        at.x = std::clamp(at.x + static_cast<int>(random() % 3) - 1, 0, s.grid.cols() - 1);
        at.y = std::clamp(at.y + static_cast<int>(random() % 3) - 1, 0, s.grid.rows() - 1);
        t += s.grid.cellSize() / s.speed_mps * (random() % 2 ? 1.0 : std::sqrt(2.0));
      }
      reserved.add(route);
      const std::vector<Motion> motions = motionsOf(route, s);
      every.insert(every.end(), motions.begin(), motions.end());
    }
    std::uniform_real_distribution<double> x(-300.0, 10300.0), y(-300.0, 4300.0),
        offset(-400.0, 400.0), t0(0.0, 900.0);
    int blocked = 0;
    for (int q = 0; q < 20000; ++q) {
      const double start = t0(random);
      const Point from{x(random), y(random)};
      const Motion asked{from,  {from.x + offset(random), from.y + offset(random)},
                         start, start + 20.0,
                         80.0,  80.0};
      const bool brute = std::any_of(every.begin(), every.end(), [&](const Motion& other) {
        return closestDistance(asked, other, s.fleet.vertical_separation_m) < separation_m;
      });
      ASSERT_EQ(reserved.blocked({}, asked), brute) << "query " << q << " at " << separation_m;
      blocked += brute;
    }
    // Both answers are common enough to mean something.
    EXPECT_GT(blocked, 1000) << separation_m;
    EXPECT_LT(blocked, 19000) << separation_m;
  }
}

}  // namespace
}  // namespace skyroute
