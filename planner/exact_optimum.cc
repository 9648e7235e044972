#include "planner/exact_optimum.h"

#include "planner/shortest_path.h"
#include "sim_world/rollout.h"

namespace skyroute {

RunResult planOptimal(const Scenario& scenario, GridWorld world, std::uint64_t seed) {
  const OptimalPlan plan = solveExactOptimum(world, scenario.learning.gamma);
  RunResult result;
  result.algorithm = kOptimalName;
  result.seed = seed;
  result.greedy = rollout(
      world, [&](const Observation& o) { return plan.policy[static_cast<std::size_t>(o.cell)]; },
      seed);
  return result;
}

}  // namespace skyroute
