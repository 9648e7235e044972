#include "planner/exact_optimum.h"

#include "planner/shortest_path.h"
#include "sim_world/rollout.h"

namespace skyroute {

RunResult planOptimal(const Scenario& scenario, GridWorld world, std::uint64_t seed) {
  // With mobility legs the plan is per (cell, serving cell) entry, o.mdp_state.
  const OptimalPlan plan = world.radio().legs.empty()
                               ? solveExactOptimum(world, scenario.learning.gamma)
                               : solveExactOptimum(LegMdp(world), scenario.learning.gamma);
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
