// The fleet through the network it shares: where a route's UAV is at each sample, the
// network over a plan's time, and the interference-aware planner's best responses on the
// Challita-like scenario (scenarios/challita_fleet.yaml) and with the network free.
#include "planner/fleet_interference.h"

#include <gtest/gtest.h>

#include "cellular_channel/channel_model.h"
#include "common/state_moves.h"
#include "planner/fleet_network.h"
#include "tests/test_fleet.h"

namespace skyroute {
namespace {

struct Challita : test::FleetScenario {
  Challita() : FleetScenario("challita_fleet") {}
};

TEST(FleetNetwork, AUavIsOverItsTakeOffClimbingTheNearerCellMovingAndItsDestinationLanding) {
  const Challita c;
  const Scenario& s = c.scenario;
  TimedRoute r;
  r.departure_s = 10.0;
  r.steps = {{{0, 0, 0}, 14.0}, {{1, 0, 0}, 16.0}, {{2, 0, 0}, 18.0}};
  r.arrived = true;
  const int a = worldState(s.grid, {0, 0, 0}), b = worldState(s.grid, {1, 0, 0}),
            d = worldState(s.grid, {2, 0, 0});
  EXPECT_EQ(stateAt(r, s, 9.99), -1);  // on the ground
  EXPECT_EQ(stateAt(r, s, 10.0), a);   // climbing
  EXPECT_EQ(stateAt(r, s, 14.99), a);  // the first half of the move
  EXPECT_EQ(stateAt(r, s, 15.0), b);   // the second
  EXPECT_EQ(stateAt(r, s, 18.0), d);   // descending over the destination
  const double landed = landingMotion(s, {2, 0, 0}, 18.0).t1;
  EXPECT_EQ(stateAt(r, s, landed - 1e-6), d);
  EXPECT_EQ(stateAt(r, s, landed), -1);
  r.arrived = false;  // a route that never arrives leaves the air at its last step
  EXPECT_EQ(stateAt(r, s, 18.0), -1);
}

TEST(FleetNetwork, APlansNetworkIsEverySamplesInstantOfTheUavsInTheAir) {
  const Challita c;
  const FleetPlan plan = planFleetIndependent(c.scenario, c.radio);
  const FleetNetworkTimeline t = networkOver(c.scenario, c.network, plan.routes);
  ASSERT_FALSE(t.times_s.empty());
  for (std::size_t k : {std::size_t{0}, t.times_s.size() / 2}) {
    const NetworkInstant n =
        shareNetwork(c.network, airborneStates(plan.routes, c.scenario, t.times_s[k]));
    EXPECT_EQ(t.site_load[k], n.site_load);
    EXPECT_EQ(t.rise_db[k], n.rise_db);
  }
  for (std::size_t u = 0; u < plan.routes.size(); ++u) EXPECT_GT(t.uavs[u].airborne_s, 0.0);
}

TEST(FleetInterference, BestResponsesSettleClearOfEachOtherAndBelowThePrioritisedPrice) {
  const Challita c;
  const FleetPlan plan = planFleetInterference(c.scenario, c.radio, c.network);
  ASSERT_GE(plan.rounds.size(), 2u);
  EXPECT_EQ(plan.rounds.back().changed, 0);   // settled within fleet.interference.max_rounds
  EXPECT_GT(plan.rounds.front().changed, 0);  // the network's prices moved some route
  for (std::size_t r = 1; r < plan.rounds.size(); ++r)
    EXPECT_LE(plan.rounds[r].summed_price, plan.rounds[r - 1].summed_price);
  EXPECT_TRUE(conflicts(plan.routes, c.scenario).empty());
  for (const TimedRoute& r : plan.routes) EXPECT_TRUE(r.arrived);
  // The ground sites' mean rise over thermal below the shortest paths'.
  const FleetPlan shortest = planFleetIndependent(c.scenario, c.radio);
  EXPECT_LT(networkOver(c.scenario, c.network, plan.routes).mean_rise_db,
            networkOver(c.scenario, c.network, shortest.routes).mean_rise_db);
  // The same bits from the same input.
  const FleetPlan again = planFleetInterference(c.scenario, c.radio, c.network);
  for (std::size_t u = 0; u < plan.routes.size(); ++u) {
    EXPECT_EQ(again.routes[u].cost, plan.routes[u].cost);
    EXPECT_EQ(again.routes[u].network_cost, plan.routes[u].network_cost);
    EXPECT_EQ(again.routes[u].steps.size(), plan.routes[u].steps.size());
  }
}

TEST(FleetInterference, AFreeNetworkLeavesThePrioritisedPlanAsItIs) {
  Challita c;
  c.scenario.fleet.interference.outage_per_s = 0.0;
  c.scenario.fleet.interference.rise_per_db_s = 0.0;
  const FleetPlan plan = planFleetInterference(c.scenario, c.radio, c.network);
  const FleetPlan prioritised = planFleetPrioritised(c.scenario, c.radio);
  ASSERT_EQ(plan.rounds.size(), 1u);
  EXPECT_EQ(plan.rounds[0].changed, 0);
  for (std::size_t u = 0; u < plan.routes.size(); ++u) {
    EXPECT_EQ(plan.routes[u].cost, prioritised.routes[u].cost);
    EXPECT_EQ(plan.routes[u].network_cost, 0.0);
    EXPECT_EQ(plan.routes[u].departure_s, prioritised.routes[u].departure_s);
  }
}

}  // namespace
}  // namespace skyroute
