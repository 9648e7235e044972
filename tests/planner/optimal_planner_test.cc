// The exact planner against optima worked out by hand.
#include "planner/optimal_planner.h"

#include <gtest/gtest.h>

#include "planner/exact_optimum.h"
#include "tests/test_world.h"

namespace skyroute {
namespace {

// 5 x 3 cells of 100 m; the 100 m zone around (250, 250) covers (1, 2), (2, 2), (3, 2)
// and (2, 1), but (2, 1) is a no-fly cell, so the straight route is blocked.
//   over the top:    (1,1) -1, (1,2) -0.3, (2,2) -0.3, (3,2) -0.3, (3,1) -1, goal +10 = 7.1
//   along the bottom: five moves at -1, goal +10                                   = 5.0
const char* const kDetour = R"(name: detour
area: {width_m: 500, height_m: 300, cell_size_m: 100}
sites: [{name: A, x_m: 250, y_m: 250}]
start: [0, 1]
goal: [4, 1]
no_fly: [[2, 1]]
channel: {reliable_zone: {max_distance_m: 100}}
)";

TEST(OptimalPlanner, TakesTheCoveredDetour) {
  test::TestWorld s(kDetour);
  const OptimalPlan plan = solveOptimal(s.world, 1.0);
  EXPECT_TRUE(plan.converged);
  EXPECT_NEAR(plan.values[static_cast<std::size_t>(s.world.startCell())], 7.1, 1e-12);
  // From (3, 2), one move from (3, 1) then the goal: -1 + 10.
  EXPECT_NEAR(plan.values[static_cast<std::size_t>(s.scenario.grid.index({3, 2}))], 9.0, 1e-12);

  const RunResult run = planOptimal(s.scenario, s.world, 0);
  EXPECT_NEAR(run.greedy.stats.episode_return, 7.1, 1e-12);
  EXPECT_EQ(run.greedy.stats.steps, 6);
  EXPECT_TRUE(run.greedy.stats.reached_goal);
  EXPECT_EQ(run.greedy.path.front(), (Cell{0, 1}));
  EXPECT_EQ(run.greedy.path.back(), (Cell{4, 1}));
  EXPECT_EQ(run.greedy.path[3], (Cell{2, 2}));  // over the top
}

TEST(OptimalPlanner, DiscountingIsHonoured) {
  test::TestWorld s(kDetour);
  // gamma = 0.5 from (3, 1): the goal at once, +10; from (3, 0): -1 + 0.5 * 10 = 4.
  const OptimalPlan plan = solveOptimal(s.world, 0.5);
  EXPECT_DOUBLE_EQ(plan.values[static_cast<std::size_t>(s.scenario.grid.index({3, 1}))], 10.0);
  EXPECT_DOUBLE_EQ(plan.values[static_cast<std::size_t>(s.scenario.grid.index({3, 0}))], 4.0);
}

TEST(OptimalPlanner, StepLimitBoundsTheHorizon) {
  // With at most 3 steps the goal (6 steps away) is out of reach; the best three moves
  // head into the zone: (1,1) -1, (1,2) -0.3, (2,2) -0.3 = -1.6.
  test::TestWorld s(std::string(kDetour) + "episode: {max_steps: 3}\n");
  ASSERT_EQ(s.world.maxSteps(), 3);
  const OptimalPlan plan = solveOptimal(s.world, 1.0);
  EXPECT_FALSE(plan.converged);
  EXPECT_EQ(plan.sweeps, 3);
  EXPECT_NEAR(plan.values[static_cast<std::size_t>(s.world.startCell())], -1.6, 1e-12);
}

}  // namespace
}  // namespace skyroute
