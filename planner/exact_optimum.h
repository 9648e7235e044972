// The exact optimum of a scenario's world as a run, so reports treat it as they treat
// every learner: planner/shortest_path.h where the optimum is a shortest path
// (Dijkstra), value iteration (planner/optimal_planner.h) otherwise, flown once from the
// take-off by its greedy policy.
#pragma once

#include <cstdint>

#include "common/run_result.h"
#include "common/scenario.h"
#include "planner/optimal_planner.h"
#include "sim_world/grid_world.h"

namespace skyroute {

// The exact optimum's plan of the world: per state, or with mobility legs per (cell,
// serving cell) entry; either way indexed by Observation::mdp_state.
OptimalPlan exactPlan(const GridWorld& world, double gamma);

// The seed only labels the result (the world draws nothing for the optimum).
RunResult planOptimal(const Scenario& scenario, GridWorld world, std::uint64_t seed);

}  // namespace skyroute
