// What the interference-aware planner keeps between its best responses (planner/
// network_instants.h, planner/priced_values.h, Reservations::remove), each against what
// it stands for: the sampled states against stateAt at every sample, a kept instant only
// for exactly its states, a reservation set with an owner taken out against asking every
// other reserved motion, and the priced values with no price against the whole Dijkstra
// of the exact planner and with random prices against relaxing every move, mission after
// mission on one world, asking a rate only of the states they reach.
#include "planner/network_instants.h"

#include <algorithm>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "planner/fleet_network.h"
#include "planner/fleet_planner.h"
#include "planner/priced_values.h"
#include "planner/shortest_path.h"
#include "planner/space_time_search.h"
#include "tests/test_fleet.h"

namespace skyroute {
namespace {

TEST(SampledStates, EverySampleIsStateAtThereAndFollowsAChangedRoute) {
  const test::FleetScenario c("challita_fleet");
  const Scenario& s = c.scenario;
  std::vector<TimedRoute> routes = planFleetIndependent(s, c.radio).routes;
  SampledStates sampled(s, routes);
  const auto expectStateAt = [&](const std::string& when) {
    const double end = flightEnd(s, routes) + 30.0;  // past the last landing too
    for (long long k = 0; static_cast<double>(k) * s.fleet.network.sample_s < end; ++k) {
      const double t = static_cast<double>(k) * s.fleet.network.sample_s;
      for (std::size_t u = 0; u < routes.size(); ++u)
        ASSERT_EQ(sampled.at(u, k), stateAt(routes[u], s, t)) << when << ", UAV " << u << ", " << k;
      ASSERT_EQ(sampled.airborneAt(k, 1), airborneStates(routes, s, t, 1)) << when << ", " << k;
    }
  };
  expectStateAt("planned");
  routes[1] = routes[0];  // UAV 1 flies UAV 0's route, an hour later
  routes[1].departure_s += 3600.0;
  for (TimedCell& step : routes[1].steps) step.time_s += 3600.0;
  sampled.update(1, routes[1]);
  expectStateAt("changed");
}

TEST(SampleInstants, AKeptInstantIsFoundOnlyForTheStatesItWasSolvedFor) {
  const test::FleetScenario c("challita_fleet");
  SampleInstants kept;
  EXPECT_EQ(kept.find(3, {5, 9}), nullptr);
  const NetworkInstant solved = shareNetwork(c.network, {5, 9});
  const PricingInstant& stored = kept.store(3, {5, 9}, PricingInstant(solved));
  EXPECT_EQ(kept.find(3, {5, 9}), &stored);
  EXPECT_EQ(stored.interference_mw, solved.interference_mw);
  EXPECT_EQ(kept.find(3, {9, 5}), nullptr);  // the same UAVs in another order: other sums
  EXPECT_EQ(kept.find(3, {5}), nullptr);
  EXPECT_EQ(kept.find(2, {5, 9}), nullptr);
  EXPECT_EQ(kept.find(40, {5, 9}), nullptr);
  kept.store(3, {5}, PricingInstant(shareNetwork(c.network, {5})));
  EXPECT_EQ(kept.find(3, {5, 9}), nullptr);  // replaced
  EXPECT_NE(kept.find(3, {5}), nullptr);
}

TEST(Reservations, AnOwnerTakenOutBlocksNothingAndTheOthersBlockAsBefore) {
  const test::FleetScenario c("challita_fleet");
  Scenario s = c.scenario;
  s.fleet.separation_m = 60.0;
  std::mt19937 random(5);
  std::uniform_int_distribution<int> col(0, s.grid.cols() - 1), row(0, s.grid.rows() - 1);
  std::vector<TimedRoute> routes(12);
  for (std::size_t r = 0; r < routes.size(); ++r) {
    routes[r].arrived = true;
    routes[r].departure_s = 5.0 * static_cast<double>(r);
    Cell at{col(random), row(random), 0};
    double t = routes[r].departure_s + 10.0;
    for (int k = 0; k < 25; ++k) {
      routes[r].steps.push_back({at, t});
      at.x = std::clamp(at.x + static_cast<int>(random() % 3) - 1, 0, s.grid.cols() - 1);
      at.y = std::clamp(at.y + static_cast<int>(random() % 3) - 1, 0, s.grid.rows() - 1);
      t += s.grid.cellSize() / s.speed_mps;
    }
  }
  Reservations reserved(s, s.grid.cellSize() / s.speed_mps);
  for (std::size_t r = 0; r < routes.size(); ++r) reserved.add(routes[r], static_cast<int>(r));
  reserved.remove(4);
  reserved.remove(7);
  reserved.add(routes[7], 7);  // planned again: the same route back
  std::uniform_real_distribution<double> x(0.0, 800.0), offset(-40.0, 40.0), t0(0.0, 150.0);
  int blocked = 0;
  for (int q = 0; q < 5000; ++q) {
    const double start = t0(random);
    const Point from{x(random), x(random)};
    const Motion asked{from,         {from.x + offset(random), from.y + offset(random)},
                       start,        start + 5.0,
                       s.altitude_m, s.altitude_m};
    const int asker = q % 12;
    bool brute = false;
    for (std::size_t r = 0; r < routes.size(); ++r) {
      if (r == 4 || static_cast<int>(r) == asker) continue;
      for (const Motion& m : motionsOf(routes[r], s))
        brute = brute || closestDistance(asked, m, s.fleet.vertical_separation_m) < 60.0;
    }
    ASSERT_EQ(reserved.blockedExcept(asker, asked), brute) << "query " << q;
    blocked += brute;
  }
  EXPECT_GT(blocked, 200);  // both answers common enough to mean something
  EXPECT_LT(blocked, 4800);
}

TEST(PricedValues, WithNoPriceTheyAreTheWholeDijkstrasMissionAfterMission) {
  const test::FleetScenario c("challita_fleet");
  const std::vector<Mission>& missions = c.scenario.fleet.missions;
  GridWorld world(missionScenario(c.scenario, missions.front()), c.radio);
  PricedValues priced(world);
  for (const Mission& m : missions) {
    aimWorld(world, m);
    priced.aim([](int) { return 0.0; }, 30.0);
    const std::optional<OptimalPlan> whole = solveShortestPath(world, 1.0);
    ASSERT_TRUE(whole.has_value()) << m.id;
    for (int s = 0; s < world.stateCount(); ++s) {
      if (world.isNoFly(s)) continue;  // the exact planner's 0; never entered
      ASSERT_NEAR(priced.value(s), whole->values[static_cast<std::size_t>(s)], 1e-9)
          << m.id << ", state " << s;
    }
  }
}

// Minus the cheapest priced cost to the destination by relaxing every move until none
// lowers a cost (Bellman and Ford): what the header's formula says, by another road.
std::vector<double> pricedByRelaxation(const GridWorld& world, const std::vector<double>& rate,
                                       double landing_s) {
  const std::size_t states = static_cast<std::size_t>(world.stateCount());
  std::vector<double> cost(states, std::numeric_limits<double>::infinity());
  for (std::size_t s = 0; s < states; ++s)
    if (world.isGoal(static_cast<int>(s))) cost[s] = landing_s * rate[s];
  for (bool lowered = true; lowered;) {
    lowered = false;
    for (int s = 0; s < world.stateCount(); ++s) {
      if (world.isGoal(s)) continue;
      for (int a = 0; a < world.actionCount(); ++a) {
        const Transition& t = world.transition(s, a);
        if (t.invalid) continue;
        const std::size_t from = static_cast<std::size_t>(s), to = static_cast<std::size_t>(t.next);
        const double via =
            cost[to] + (-t.reward + 0.5 * world.flightSeconds(t) * (rate[from] + rate[to]));
        if (via < cost[from] - 1e-12) {
          cost[from] = via;
          lowered = true;
        }
      }
    }
  }
  for (double& c : cost) c = -c;
  return cost;
}

TEST(PricedValues, ArePricedCostsToGoAskingARateOnlyOfTheStatesTheyReach) {
  const test::FleetScenario c("challita_fleet");
  const std::vector<Mission>& missions = c.scenario.fleet.missions;
  GridWorld world(missionScenario(c.scenario, missions.front()), c.radio);
  PricedValues priced(world);
  std::mt19937 draw(7);
  std::uniform_real_distribution<double> price(0.0, 0.05);  // a second in the air at most
  std::vector<double> rate(static_cast<std::size_t>(world.stateCount()));
  for (double& r : rate) r = price(draw);
  for (const Mission& m : missions) {
    aimWorld(world, m);
    std::vector<char> asked(rate.size(), 0);
    priced.aim(
        [&](int s) {
          asked[static_cast<std::size_t>(s)] = 1;
          return rate[static_cast<std::size_t>(s)];
        },
        30.0);
    // The take-off alone first: not the whole map (the whole Dijkstra settled and rated
    // every state).
    const double take_off = priced.value(world.startCell());
    const long long rated = std::count(asked.begin(), asked.end(), 1);
    EXPECT_LT(priced.settled(), world.stateCount()) << m.id;
    EXPECT_LT(rated, world.stateCount()) << m.id;
    const std::vector<double> relaxed = pricedByRelaxation(world, rate, 30.0);
    EXPECT_NEAR(take_off, relaxed[static_cast<std::size_t>(world.startCell())], 1e-9) << m.id;
    for (int s = 0; s < world.stateCount(); ++s) {
      if (world.isNoFly(s)) continue;
      ASSERT_NEAR(priced.value(s), relaxed[static_cast<std::size_t>(s)], 1e-9)
          << m.id << ", state " << s;
    }
  }
  // A price of 1 a second in every state: the take-off's value falls by its route's time
  // in the air, the landing's 30 s at least.
  aimWorld(world, missions.front());
  priced.aim([](int) { return 0.0; }, 30.0);
  const double unpriced = priced.value(world.startCell());
  priced.aim([](int) { return 1.0; }, 30.0);
  EXPECT_LT(priced.value(world.startCell()), unpriced - 30.0);
}

}  // namespace
}  // namespace skyroute
