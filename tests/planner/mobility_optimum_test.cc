// The exact optimum with rewards.handover on the paper's map: it plans on the (cell,
// serving cell) MDP (planner/leg_mdp.h), equals value iteration there bit for bit, earns
// in the world exactly what it planned, and trades distance for fewer handovers.
#include <gtest/gtest.h>

#include "cellular_channel/handover.h"
#include "planner/exact_optimum.h"
#include "planner/shortest_path.h"

namespace skyroute {
namespace {

struct Paper {
  explicit Paper(double handover)
      : scenario(loadScenario(SKYROUTE_SOURCE_DIR "/scenarios/paper.yaml")) {
    scenario.rewards.handover = handover;
    model = makeChannelModel(scenario);
    radio = buildRadioMap(scenario, *model);
  }
  Scenario scenario;
  std::unique_ptr<ChannelModel> model;
  RadioMap radio;
};

TEST(MobilityOptimum, OnThePaperMapRewardsHandoverChangesTheRouteAndLowersItsHandovers) {
  const Paper off(0.0), on(-1.0);
  ASSERT_TRUE(off.radio.legs.empty());
  ASSERT_FALSE(on.radio.legs.empty());
  const RunResult without = planOptimal(off.scenario, GridWorld(off.scenario, off.radio), 1);
  const RunResult with = planOptimal(on.scenario, GridWorld(on.scenario, on.radio), 1);
  ASSERT_TRUE(without.greedy.stats.reached_goal && with.greedy.stats.reached_goal);
  EXPECT_NE(with.greedy.path, without.greedy.path);
  // Flown whole, filters and timers carried across the legs: 9 handovers become 7.
  const int before = flyPath(off.scenario, *off.model, without.greedy.path).metrics.handovers;
  const int after = flyPath(on.scenario, *on.model, with.greedy.path).metrics.handovers;
  EXPECT_EQ(before, 9);
  EXPECT_EQ(after, 7);
}

TEST(MobilityOptimum, IsValueIterationsOptimumOnTheAugmentedStateBitForBit) {
  const Paper on(-1.0);
  GridWorld world(on.scenario, on.radio);
  const LegMdp mdp(world);
  const OptimalPlan iterated = solveOptimal(mdp, 1.0);
  const std::optional<OptimalPlan> shortest = solveShortestPath(mdp, 1.0);
  ASSERT_TRUE(iterated.converged);
  ASSERT_TRUE(shortest.has_value());
  // Along value iteration's route and the planner's, every entry's value the same bits.
  for (const OptimalPlan* plan : {&iterated, &*shortest}) {
    int entry = mdp.startCell();
    for (int step = 0; !mdp.isGoal(entry) && step <= mdp.maxSteps(); ++step) {
      EXPECT_EQ(shortest->values[static_cast<std::size_t>(entry)],
                iterated.values[static_cast<std::size_t>(entry)])
          << "entry " << entry;
      entry = mdp.transition(entry, plan->policy[static_cast<std::size_t>(entry)]).next;
    }
    EXPECT_TRUE(mdp.isGoal(entry));
  }
  // The world pays the planned return, bit for bit: the handovers are in its rewards.
  const RunResult flown = planOptimal(on.scenario, world, 1);
  EXPECT_EQ(flown.greedy.stats.episode_return, iterated.values[0]);
  // The plain MDP's optimum is worth more: the handovers cost.
  const Paper off(0.0);
  EXPECT_GT(solveOptimal(GridWorld(off.scenario, off.radio), 1.0)
                .values[static_cast<std::size_t>(world.startCell())],
            iterated.values[0]);
}

}  // namespace
}  // namespace skyroute
