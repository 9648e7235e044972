// The exact optimum as a shortest path (Dijkstra), where the MDP is one: the discount is
// 1, moves are deterministic (the world's are), and no move but the one into the
// destination pays a positive reward. Then the best return from a cell is minus the
// cheapest cost of reaching the destination, with cost = -reward per move and the move
// into the destination costing -goal; Dijkstra from the destination over the reversed
// transition table finds it for every cell in O(E log V) instead of value iteration's
// O(E x longest path).
//
// The values it gives are those value iteration converges to, bit for bit: each is
// r(s, a) + V(s') for the best move, summed in the same order (tests/learner compare the
// two on every scenario and on random maps). Value iteration stays for gamma < 1, for
// positive move rewards, and when the cheapest route needs more than episode.max_steps
// moves (the step-limited optimum differs there).
//
// Many routes often share the best return (Table I pays per move, and judges coverage at
// the cell's centre). Among them the policy takes the route that flies the fewest metres
// outside the reliable zone (so the most of eq. 4's coverage), then the shortest, so that
// no route of the same return is both shorter and better covered: the optimum's points
// are on the length-coverage front. Value iteration's greedy policy takes the lowest
// action on a tie instead; its return is the same (up to rounding in the last bits).
// Taken in Dijkstra's settling order, the policy never circles, also where moves cost
// nothing (rewards.reliable_move: 0) and whole regions tie.
#pragma once

#include <optional>

#include "planner/optimal_planner.h"

namespace skyroute {

// The plan, or nullopt where the shortest path is not the optimum (see above). Cells
// that cannot reach the destination keep the value -infinity and action 0.
std::optional<OptimalPlan> solveShortestPath(const GridWorld& world, double gamma);
std::optional<OptimalPlan> solveShortestPath(const LegMdp& mdp, double gamma);

// solveShortestPath where it applies, else solveOptimal (value iteration).
OptimalPlan solveExactOptimum(const GridWorld& world, double gamma);
OptimalPlan solveExactOptimum(const LegMdp& mdp, double gamma);

}  // namespace skyroute
