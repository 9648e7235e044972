// Potential-based reward shaping (Ng, Harada & Russell, "Policy invariance under reward
// transformations", ICML 1999): every reward r of a move s -> s' becomes
//   r + gamma Phi(s') - Phi(s),   Phi(s') = 0 when s' is terminal,
// which leaves the optimal policies unchanged (their Theorem 1; with gamma = 1 it needs
// Phi = 0 at the destination, which holds here). It is the same as starting Q at Phi
// (Wiewiora 2003), so the learner's untried moves look as good as the best case.
//
// The potential here is the best case of the flight still to go, an upper bound of the
// optimal value V*(s):
//   Phi(s) = goal - c (d(s) - L)  away from the destination,  0 over it
// d the fewest cell lengths from s to the destination with the scenario's moves (the
// octile distance max + (sqrt 2 - 1) min with diagonal moves, Manhattan without; layers
// do not count, the destination is one in every layer), L the longest move (sqrt 2 or
// 1: the last move pays `goal` instead of its length), c the cheapest cost of a cell
// length flown, -max(move, reliable_move) (0 if moves are free). No route does better,
// so an untried move (Q = 0 on the shaped rewards) looks at least as good as it can be:
// the learner's optimism is admissible, as A*'s heuristic is, and exploration stops
// only where it cannot pay.
#pragma once

#include "common/scenario.h"
#include "sim_world/grid_world.h"

namespace skyroute {

class ShapingPotential {
 public:
  ShapingPotential() = default;  // no shaping: Phi = 0
  // The scenario's learning.shaping, for its moves, rewards and destination.
  explicit ShapingPotential(const Scenario& scenario);

  bool enabled() const { return enabled_; }
  // To the observation's own destination (a mission's, Observation::goal), so that the
  // potential is of the state a learner that sees the destination is in.
  double at(const Observation& o) const { return atCell(o.position, o.goal); }
  // Of world state `state` (layer * cells + cell), to the scenario's destination.
  double atState(int state) const;
  // The shaped reward of a move from a state of potential `from` to `to`.
  double shape(double reward, double from, const Observation& to, bool terminated,
               double gamma) const {
    if (!enabled_) return reward;
    return reward + (terminated ? 0.0 : gamma * at(to)) - from;
  }

 private:
  bool enabled_ = false;
  bool diagonal_ = false;
  double cost_per_cell_ = 0.0;
  double last_move_cells_ = 1.0;
  double goal_reward_ = 0.0;
  Cell goal_;
  Grid grid_;
  double atCell(Cell c, Cell goal) const;
};

}  // namespace skyroute
