// The exact optimum of the world's MDP by value iteration on its own transition table,
// so every learned path can be reported against the best possible one.
//
// V_0 = 0 and V_k(s) = max_a [ r(s, a) + gamma * V_{k-1}(s') ], with the destination
// terminal. V_k is the best return within k steps, so stopping at k = max_steps gives
// the optimum of the step-limited MDP exactly; iteration stops earlier once V no longer
// changes, at which point the greedy policy is stationary.
#pragma once

#include <vector>

#include "planner/leg_mdp.h"
#include "sim_world/grid_world.h"

namespace skyroute {

struct OptimalPlan {
  std::vector<double> values;  // V(s) per state (per entry on a LegMdp)
  std::vector<int> policy;     // greedy action per state (lowest index on a tie)
  int sweeps = 0;
  bool converged = false;  // V stopped changing before max_steps sweeps
};

OptimalPlan solveOptimal(const GridWorld& world, double gamma);
// The same on the (cell, serving cell) MDP: values and policy per entry.
OptimalPlan solveOptimal(const LegMdp& mdp, double gamma);

}  // namespace skyroute
