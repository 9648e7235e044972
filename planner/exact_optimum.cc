#include "planner/exact_optimum.h"

#include "planner/shortest_path.h"
#include "sim_world/rollout.h"

namespace skyroute {

OptimalPlan exactPlan(const GridWorld& world, double gamma) {
  return world.radio().legs.empty() ? solveExactOptimum(world, gamma)
                                    : solveExactOptimum(LegMdp(world), gamma);
}

RunResult planOptimal(const Scenario& scenario, GridWorld world, std::uint64_t seed) {
  const OptimalPlan plan = exactPlan(world, scenario.learning.gamma);
  RunResult result;
  result.algorithm = kOptimalName;
  result.seed = seed;
  result.greedy = rollout(
      world,
      [&](const Observation& o) { return plan.policy[static_cast<std::size_t>(o.mdp_state)]; },
      seed);
  return result;
}

}  // namespace skyroute
