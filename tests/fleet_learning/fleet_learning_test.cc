// A fleet learned by best responses and at once (fleet_learning/): a move into another UAV's
// airspace is refused as a no-fly move is, so the learned fleet that lands is
// conflict-free by construction; on the paper's map its 8 UAVs land, none closer than
// the separation, each no cheaper than its own optimum, the same bits for the same seed.
#include "fleet_learning/fleet_learning.h"

#include <gtest/gtest.h>

#include "cellular_channel/channel_model.h"
#include "common/error.h"
#include "common/state_moves.h"
#include "fleet_learning/shared_sky.h"
#include "planner/fleet_interference.h"
#include "tests/test_fleet.h"

namespace skyroute {
namespace {

struct PaperFleet : test::FleetScenario {
  PaperFleet() : FleetScenario("paper_fleet") {}
};

// The move of `world` from `from` to `to`, by its action index.
int actionTo(const GridWorld& world, int from, int to) {
  for (int a = 0; a < world.actionCount(); ++a)
    if (!world.transition(from, a).invalid && world.transition(from, a).next == to) return a;
  return -1;
}

// U1 takes off from [1, 2]; another UAV hovers over [2, 2], east of it, the whole time:
// the move east is refused (U1 stays, pays rewards.invalid, hovers one move's time), the
// move north is not.
TEST(SharedSky, AMoveIntoAnotherUavsAirspaceIsRefusedAsANoFlyMove) {
  const PaperFleet p;
  const Mission& m = p.scenario.fleet.missions[0];
  const Scenario s = missionScenario(p.scenario, m);
  GridWorld world = missionWorld(GridWorld(s, p.radio), m);
  TimedRoute blocker;
  blocker.departure_s = -100.0;
  blocker.steps = {{{2, 2, 0}, -90.0}, {{2, 2, 0}, 10'000.0}};
  Reservations others(p.scenario, p.scenario.grid.cellSize() / p.scenario.speed_mps);
  others.add(blocker);
  const std::vector<double> rates(static_cast<std::size_t>(world.stateCount()), 0.0);
  SharedSky sky(s, world, m, others, rates);
  sky.begin(1);
  const double wait_s = s.grid.cellSize() / s.speed_mps;
  const double t0 = sky.route().steps.back().time_s;
  const int here = worldState(s.grid, {1, 2, 0});
  StepResult r = sky.step(actionTo(world, here, worldState(s.grid, {2, 2, 0})));
  EXPECT_EQ(r.reward, s.rewards.invalid);
  EXPECT_EQ(r.observation.position, (Cell{1, 2, 0}));
  EXPECT_EQ(sky.refusals(), 1);
  ASSERT_EQ(sky.route().steps.size(), 2u);
  EXPECT_EQ(sky.route().steps.back().cell, (Cell{1, 2, 0}));
  EXPECT_DOUBLE_EQ(sky.route().steps.back().time_s, t0 + wait_s);
  EXPECT_DOUBLE_EQ(sky.route().cost, hoverCost(s, p.radio, here));
  r = sky.step(actionTo(world, here, worldState(s.grid, {1, 3, 0})));
  EXPECT_EQ(r.observation.position, (Cell{1, 3, 0}));
  EXPECT_EQ(sky.refusals(), 1);
  EXPECT_FALSE(sky.conflicted());
}

TEST(FleetLearning, BestResponsesLandEveryUavConflictFreeOnThePapersMap) {
  const PaperFleet p;
  const FleetPlan learned = learnFleet(p.scenario, p.radio, p.network, {"qlearning", 1, 600});
  const FleetPlan independent = planFleetIndependent(p.scenario, p.radio);
  ASSERT_EQ(learned.routes.size(), 8u);
  for (std::size_t u = 0; u < learned.routes.size(); ++u) {
    const TimedRoute& r = learned.routes[u];
    EXPECT_TRUE(r.arrived) << r.id;
    EXPECT_EQ(r.id, p.scenario.fleet.missions[u].id);
    EXPECT_EQ(r.steps.front().cell.x, p.scenario.fleet.missions[u].start.x) << r.id;
    EXPECT_EQ(r.steps.back().cell.x, p.scenario.fleet.missions[u].goal.x) << r.id;
    EXPECT_EQ(r.steps.back().cell.y, p.scenario.fleet.missions[u].goal.y) << r.id;
    // Never below the UAV's own exact optimum with the airspace to itself.
    EXPECT_GE(r.cost, independent.routes[u].cost - 1e-9) << r.id;
  }
  EXPECT_TRUE(conflicts(learned.routes, p.scenario).empty());
  ASSERT_FALSE(learned.rounds.empty());
  int changes = 0;
  for (const FleetPlan::Round& r : learned.rounds) changes += r.changed;
  EXPECT_GE(changes, 8);                        // every UAV's first route is a change
  EXPECT_EQ(learned.rounds.back().changed, 0);  // settled
  EXPECT_NE(learned.note.find("8 of 8 UAVs landed"), std::string::npos) << learned.note;
  // The same seed, the same fleet; the summed price the last round reports is the plan's.
  const FleetPlan again = learnFleet(p.scenario, p.radio, p.network, {"qlearning", 1, 600});
  for (std::size_t u = 0; u < learned.routes.size(); ++u) {
    ASSERT_EQ(again.routes[u].steps.size(), learned.routes[u].steps.size());
    for (std::size_t i = 0; i < learned.routes[u].steps.size(); ++i) {
      EXPECT_EQ(again.routes[u].steps[i].cell, learned.routes[u].steps[i].cell);
      EXPECT_EQ(again.routes[u].steps[i].time_s, learned.routes[u].steps[i].time_s);
    }
  }
  std::vector<TimedRoute> routes = learned.routes;
  EXPECT_EQ(priceFleet(p.scenario, p.network, routes), learned.rounds.back().summed_price);
}

struct ChallitaFleet : test::FleetScenario {
  ChallitaFleet() : FleetScenario("challita_fleet") {}
};

// All learning at once, first come first served in the sky (a UAV in the air holds its
// cell until it leaves it): on the Challita-like fleet, 8 of the 20 greedy fleets flown
// during the learning landed conflict-free with learner seed 2; the plan is the cheapest
// of them, conflict-free, every UAV landed; too little learning finds none, and says so.
TEST(FleetLearning, LearningAtOnceCountsItsConflictFreeFleetsAndKeepsTheCheapest) {
  const ChallitaFleet c;
  const FleetPlan plan = learnFleetTogether(c.scenario, c.radio, c.network, {"qlearning", 2, 0});
  EXPECT_EQ(plan.algorithm, kFleetLearnedTogetherName);
  EXPECT_NE(plan.note.find("8 of 20 greedy fleets landed conflict-free (every 150 episodes)"),
            std::string::npos)
      << plan.note;
  ASSERT_EQ(plan.rounds.size(), 20u);
  ASSERT_EQ(plan.routes.size(), 5u);
  for (const TimedRoute& r : plan.routes) EXPECT_TRUE(r.arrived) << r.id;
  EXPECT_TRUE(conflicts(plan.routes, c.scenario).empty());
  try {
    learnFleetTogether(c.scenario, c.radio, c.network, {"qlearning", 2, 5});
    ADD_FAILURE() << "five episodes found a fleet";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("0 of 5 greedy fleets landed conflict-free"),
              std::string::npos)
        << e.what();
  }
}

TEST(FleetLearning, OnlyATabularLearnerLearnsAFleet) {
  const PaperFleet p;
  EXPECT_THROW(learnFleet(p.scenario, p.radio, p.network, {"dqn", 1, 1}), UsageError);
  EXPECT_THROW(learnFleet(p.scenario, p.radio, p.network, {"optimal", 1, 1}), UsageError);
}

}  // namespace
}  // namespace skyroute
