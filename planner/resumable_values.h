// The values solveShortestPath gives (planner/shortest_path.h), computed only as far as
// they are asked for: the reverse resumable A* of Silver ("Cooperative Pathfinding", AIIDE
// 2005) from the destination over the reversed moves, aimed at the take-off, paused once
// the state asked for is settled and resumed at the next question. Its estimate of the
// cost from the take-off to a state is the cheapest move's cost (of any move not into the
// destination) times their king's distance apart: consistent (a move changes it by at
// most that one cost), so a settled state's value is exact; among equal estimates the
// state nearer the destination first. So an A* that asks for the states it pushes
// (planner/space_time_search.h) searches as with every value at hand, while a mission
// settles about the band between its two ends, not the whole map. (The values are the
// whole Dijkstra's; bit for bit on the paper's fleet, a test: equal sums by other paths
// could differ in their last bit elsewhere.)
//
// For one world turned from mission to mission in place (GridWorld::retarget): the
// reversed moves and their rewards are kept from one mission to the next, those into the
// former and the new destination (the only ones a retarget changes) taken again, and
// aim() starts again for the world's current mission.
// Unlike solveExactOptimum it does not fall back to value iteration where the cheapest
// route needs more than episode.max_steps moves: the values stay a consistent estimate
// there, and the space-time search keeps its own step limit.
#pragma once

#include <limits>
#include <tuple>
#include <utility>
#include <vector>

#include "planner/reversed_moves.h"
#include "sim_world/grid_world.h"

namespace skyroute {

class ResumableValues {
 public:
  explicit ResumableValues(const GridWorld& world);

  // Starts again for the world's current destination. False where the shortest path is
  // not the optimum: a move other than into the destination pays a positive reward (then
  // solveExactOptimum, which takes value iteration).
  bool aim();
  // The state's value (minus its cheapest cost to the destination); -infinity where the
  // destination cannot be reached, 0 in the destination and in no-fly cells.
  double value(int state);
  // States settled since aim(): what the questions cost.
  long long settled() const { return settled_count_; }

 private:
  bool movesIntoCostNothingPositive(int state) const;
  void refreshRewardsInto(int state);
  // The heuristic of the reverse A*: at least the cheapest move's cost per king's step
  // from the take-off (consistent: a move changes it by at most one cheapest move).
  double costFromTakeOffAtLeast(int state) const;
  void push(double value, int state);
  void settleUntil(int state);

  const GridWorld& world_;
  ReversedMoves reversed_;      // every valid move out of a flyable state, into goals too
  std::vector<double> reward_;  // each reversed move's reward, read in its row's order
  int goal_ = -1;               // the destination's cell (all layers) at the last aim()
  bool shortest_ = true;
  std::vector<double> values_;
  std::vector<char> settled_;
  long long settled_count_ = 0;
  double least_cost_ = std::numeric_limits<double>::infinity();  // of a move not into a goal
  int take_off_x_ = 0, take_off_y_ = 0;
  // Max-heap on minus the estimate (the cost so far plus costFromTakeOffAtLeast), ties by
  // the value (the nearer to the destination first) and by state for a fixed order; a
  // vector of its own (std::push_heap, std::pop_heap) so that aim() keeps its capacity.
  std::vector<std::tuple<double, double, int>> frontier_;
};

}  // namespace skyroute
