// The interference-aware planner's heuristic (planner/fleet_interference.h): minus the
// cheapest cost to the destination when every second in the air at a state costs that
// state's rate, each move paying its MDP cost and half its time at the rate of each of
// its ends, the landing `landing_s` at the destination's:
//
//   V(s) = -min over routes of  sum (-r(s, a) + t(s, a) (rate(s) + rate(s')) / 2)
//                              + landing_s rate(goal),
//
// exact in free airspace and consistent, so the space-time A* it guides is as narrow as
// the prioritised one's. Computed only as far as it is asked for, as ResumableValues
// (planner/resumable_values.h) computes the unpriced values: a reverse A* from the
// destination over the reversed moves aimed at the take-off, its estimate of the cost
// from the take-off the cheapest move's MDP cost times the king's distance (consistent:
// the rates are >= 0, fleet.interference's prices being <= 0), paused once the state
// asked for is settled. So a rate is asked only of the states the search reaches (their
// rate is a UAV priced beside the others' network: the most of what the whole map's
// values cost). Where a move not into the destination pays a positive reward (the
// estimate would not hold) aim() settles every state at once by label correction, as
// the whole-map Dijkstra did.
//
// For one world turned from mission to mission in place (GridWorld::retarget): the
// reversed moves, their times and their rewards are kept, those into the former and the
// new destination (the only ones a retarget changes) taken again.
#pragma once

#include <functional>
#include <limits>
#include <tuple>
#include <vector>

#include "planner/reversed_moves.h"
#include "sim_world/grid_world.h"

namespace skyroute {

class PricedValues {
 public:
  using Rate = std::function<double(int)>;  // per state, >= 0
  explicit PricedValues(const GridWorld& world);
  // Starts again for the world's current mission, at `rate`, until the next aim().
  void aim(Rate rate, double landing_s);
  // The state's value: -infinity where the destination cannot be reached.
  double value(int state);
  // States settled since aim(): what the questions cost.
  long long settled() const { return settled_count_; }

 private:
  void refreshInto(int state);
  double estimate(double cost, int state) const;
  void push(double cost, int state);
  std::tuple<double, double, int> pop();  // the frontier's least estimate
  void settle(int cell, double cost);
  void settleUntil(int state);
  const GridWorld& world_;
  ReversedMoves reversed_;                // every valid move
  std::vector<double> reward_, seconds_;  // per reversed move
  int goal_ = -1;                         // the destination's cell at the last aim()
  bool heuristic_holds_ = true;           // no move but into a goal pays a positive reward
  double least_cost_ = 0.0;               // the cheapest such move's MDP cost
  int take_off_x_ = 0, take_off_y_ = 0;
  Rate rate_;
  std::vector<double> cost_;
  std::vector<char> settled_;
  long long settled_count_ = 0;
  // Min-heap (std::greater) on the estimate, ties by the cost (the nearer to the
  // destination first) and by state for a fixed order; kept across aim()s for its capacity.
  std::vector<std::tuple<double, double, int>> frontier_;
};

}  // namespace skyroute
