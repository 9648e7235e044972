// The prioritised planner's budget and the fleet's separation check at scale: past its
// exact budget the space-time search goes on weighted and its route costs at most the
// weight times the cheapest clear one (goal reward aside); the separation check by blocks
// answers as asking every pair of motions.
#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cellular_channel/channel_model.h"
#include "planner/fleet_planner.h"
#include "planner/resumable_values.h"
#include "planner/space_time_search.h"

namespace skyroute {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The paper fleet's missions 2-8, each behind mission 1's cheapest route: searched exactly,
// and weighted 1.5 from the first expansion.
TEST(SpaceTimeBudget, PastItsExactBudgetTheRouteCostsAtMostTheWeightTimesTheCheapest) {
  const Scenario scenario = loadScenario(SKYROUTE_SOURCE_DIR "/scenarios/paper_fleet.yaml");
  const RadioMap radio = buildRadioMap(scenario, *makeChannelModel(scenario));
  const std::vector<Mission>& missions = scenario.fleet.missions;
  GridWorld world(missionScenario(scenario, missions.front()), radio);
  ResumableValues values(world);
  Reservations reserved(scenario, scenario.grid.cellSize() / scenario.speed_mps);
  long long expansions = 0;
  ASSERT_TRUE(values.aim());
  const TimedRoute first = planInSpaceTime(missionScenario(scenario, missions[0]), world, radio,
                                           values, missions[0], reserved, expansions);
  ASSERT_TRUE(first.arrived);
  reserved.add(first);
  const double goal = scenario.rewards.goal;
  int dearer = 0;
  for (std::size_t k = 1; k < missions.size(); ++k) {
    const Mission& m = missions[k];
    const Scenario s = missionScenario(scenario, m);
    aimWorld(world, m);
    ASSERT_TRUE(values.aim());
    long long exact_expanded = 0, weighted_expanded = 0;
    const TimedRoute exact = planInSpaceTime(s, world, radio, values, m, reserved, exact_expanded);
    const TimedRoute weighted = planInSpaceTime(s, world, radio, values, m, reserved,
                                                weighted_expanded, SpaceTimeBudget{1, 1.5});
    ASSERT_TRUE(exact.arrived && weighted.arrived) << m.id;
    EXPECT_EQ(exact.search_weight, 1.0) << m.id;
    EXPECT_EQ(weighted.search_weight, 1.5) << m.id;
    EXPECT_GE(weighted.cost, exact.cost - 1e-9) << m.id;  // the exact one is the cheapest
    EXPECT_LE(weighted.cost + goal, 1.5 * (exact.cost + goal) + 1e-9) << m.id;
    EXPECT_TRUE(conflicts({first, weighted}, scenario).empty()) << m.id;
    dearer += weighted.cost > exact.cost + 1e-9;
  }
  // Weighted, some routes are dearer than the cheapest (else the weight did nothing).
  EXPECT_GT(dearer, 0);
}

// Random timed routes over a 20 x 20 map of 100 m cells: the fleet's closest approach and
// every pair closer than the separation as asking every pair of motions in order.
TEST(FleetSeparation, TheBlocksAnswerAsAskingEveryPairOfMotions) {
  Scenario s = parseScenario(R"(name: open
area: {width_m: 2000, height_m: 2000, cell_size_m: 100}
sites: [{name: A, x_m: 1000, y_m: 1000}]
start: [0, 0]
goal: [19, 19]
)",
                             "open.yaml");
  std::mt19937 random(5);
  for (const double separation_m : {30.0, 150.0, 600.0}) {
    s.fleet.separation_m = separation_m;
    std::vector<TimedRoute> routes;
    for (int r = 0; r < 40; ++r) {
      TimedRoute route;
      route.arrived = r % 3 != 0;
      route.departure_s = 5.0 * static_cast<double>(random() % 40);
      Cell at{static_cast<int>(random() % 20), static_cast<int>(random() % 20), 0};
      double t = route.departure_s + 80.0 / 3.0;
      for (int k = 0; k < 60; ++k) {
        route.steps.push_back({at, t});
        at.x = std::clamp(at.x + static_cast<int>(random() % 3) - 1, 0, 19);
        at.y = std::clamp(at.y + static_cast<int>(random() % 3) - 1, 0, 19);
        t += 100.0 / 15.0 * (random() % 2 ? 1.0 : std::sqrt(2.0));
      }
      routes.push_back(route);
    }
    const std::vector<std::vector<Motion>> flights = motionsOfAll(routes, s);
    ClosestApproach closest{kInfinity, 0.0, -1, -1};
    std::vector<ClosestApproach> pairs;
    for (std::size_t i = 0; i < flights.size(); ++i) {
      for (std::size_t j = i + 1; j < flights.size(); ++j) {
        ClosestApproach pair{kInfinity, 0.0, static_cast<int>(i), static_cast<int>(j)};
        for (const Motion& a : flights[i]) {
          for (const Motion& b : flights[j]) {
            double when = 0.0;
            const double d = closestDistance(a, b, s.fleet.vertical_separation_m, &when);
            if (d < pair.distance_m) pair.distance_m = d, pair.time_s = when;
          }
        }
        if (pair.distance_m < separation_m) pairs.push_back(pair);
        if (pair.distance_m < closest.distance_m) closest = pair;
      }
    }
    const SeparationCheck check =
        checkSeparation(flights, separation_m, s.fleet.vertical_separation_m);
    EXPECT_EQ(check.closest.distance_m, closest.distance_m) << separation_m;
    EXPECT_EQ(check.closest.time_s, closest.time_s) << separation_m;
    EXPECT_EQ(check.closest.a, closest.a) << separation_m;
    EXPECT_EQ(check.closest.b, closest.b) << separation_m;
    ASSERT_EQ(check.conflicts.size(), pairs.size()) << separation_m;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      EXPECT_EQ(check.conflicts[k].a, pairs[k].a);
      EXPECT_EQ(check.conflicts[k].b, pairs[k].b);
      EXPECT_EQ(check.conflicts[k].distance_m, pairs[k].distance_m);
      EXPECT_EQ(check.conflicts[k].time_s, pairs[k].time_s);
    }
    // Both kinds of pair are common enough to mean something.
    EXPECT_GT(pairs.size(), 5u) << separation_m;
    EXPECT_LT(pairs.size(), 40u * 39u / 2u) << separation_m;
  }
}

}  // namespace
}  // namespace skyroute
