// scenarios/altitude_layers.yaml: the paper's corridor in three layers (20, 50, 80 m)
// under TR 36.777 UMa-AV, where the reliable discs widen from 50 m up. The exact optimum
// climbs, Dijkstra and value iteration agree on it exactly, and both learners find
// climbing routes.
#include <gtest/gtest.h>

#include "cellular_channel/channel_model.h"
#include "learner/training.h"
#include "planner/exact_optimum.h"
#include "planner/optimal_planner.h"
#include "planner/shortest_path.h"

namespace skyroute {
namespace {

struct Layers {
  Layers()
      : scenario(
            loadScenario(std::string(SKYROUTE_SOURCE_DIR) + "/scenarios/altitude_layers.yaml")),
        radio(buildRadioMap(scenario, *makeChannelModel(scenario))),
        world(scenario, radio) {}
  Scenario scenario;
  RadioMap radio;
  GridWorld world;
};

int highestLayer(const std::vector<Cell>& path) {
  int top = 0;
  for (const Cell& c : path) top = std::max(top, c.z);
  return top;
}

TEST(AltitudeLayers, TheOptimumClimbsForCoverage) {
  const Layers l;
  ASSERT_EQ(l.world.layerCount(), 3);
  const RunResult optimum = planOptimal(l.scenario, l.world, 1);
  ASSERT_TRUE(optimum.greedy.stats.reached_goal);
  EXPECT_EQ(optimum.greedy.path.front().z, 0);      // takes off at 20 m
  EXPECT_EQ(highestLayer(optimum.greedy.path), 1);  // climbs to 50 m, not on to 80 m
  // The same route flown at 20 m only is worse: the climb pays for itself.
  Scenario flat = l.scenario;
  flat.altitudes_m = {20.0};
  flat.start_layer = 0;
  flat.actions = ActionSet::kStandard;
  const RadioMap flat_radio = buildRadioMap(flat, *makeChannelModel(flat));
  const RunResult low = planOptimal(flat, GridWorld(flat, flat_radio), 1);
  EXPECT_GT(optimum.greedy.stats.episode_return, low.greedy.stats.episode_return);
  EXPECT_GT(optimum.greedy.stats.reliable_length_m / optimum.greedy.stats.length_m,
            low.greedy.stats.reliable_length_m / low.greedy.stats.length_m);
}

TEST(AltitudeLayers, DijkstraAndValueIterationAgreeExactly) {
  const Layers l;
  const auto shortest = solveShortestPath(l.world, 1.0);
  ASSERT_TRUE(shortest.has_value());
  const OptimalPlan iterated = solveOptimal(l.world, 1.0);
  int state = l.world.startCell();
  for (int step = 0; !l.world.isGoal(state) && step < l.world.maxSteps(); ++step) {
    const auto s = static_cast<std::size_t>(state);
    ASSERT_EQ(shortest->values[s], iterated.values[s]) << "state " << state;
    ASSERT_EQ(shortest->policy[s], iterated.policy[s]) << "state " << state;
    state = l.world.transition(state, iterated.policy[s]).next;
  }
}

TEST(AltitudeLayers, TheLearnersFindClimbingRoutes) {
  const Layers l;
  for (const char* algorithm : {"qlearning", "sarsa"}) {
    const RunResult run = trainLearner(algorithm, l.scenario, l.world, 1);
    EXPECT_TRUE(run.greedy.stats.reached_goal) << algorithm;
    EXPECT_GE(highestLayer(run.greedy.path), 1) << algorithm;
  }
}

}  // namespace
}  // namespace skyroute
