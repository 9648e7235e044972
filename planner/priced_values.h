// The interference-aware planner's heuristic (planner/fleet_interference.h): minus the
// cheapest cost to the destination when every second in the air at a state costs that
// state's rate, each move paying its MDP cost and half its time at the rate of each of
// its ends, the landing `landing_s` at the destination's:
//
//   V(s) = -min over routes of  sum (-r(s, a) + t(s, a) (rate(s) + rate(s')) / 2)
//                              + landing_s rate(goal),
//
// by Dijkstra from the destination over the reversed moves: exact in free airspace and
// consistent, so the space-time A* it guides is as narrow as the prioritised one's. For
// one world turned from mission to mission in place (GridWorld::retarget): the reversed
// moves, their times and their rewards are kept, those into the former and the new
// destination (the only ones a retarget changes) taken again.
#pragma once

#include <vector>

#include "planner/reversed_moves.h"
#include "sim_world/grid_world.h"

namespace skyroute {

class PricedValues {
 public:
  explicit PricedValues(const GridWorld& world);
  // For the world's current mission, `rates` per state.
  std::vector<double> solve(const std::vector<double>& rates, double landing_s);

 private:
  void refreshInto(int state);
  const GridWorld& world_;
  ReversedMoves reversed_;                // every valid move
  std::vector<double> reward_, seconds_;  // per reversed move
  int goal_ = -1;                         // the destination's cell at the last solve
};

}  // namespace skyroute
