// The (cell, serving cell) MDP of rewards.handover and rewards.rlf as the exact planner
// sees it: one state per entry of the radio map's mobility legs (common/mobility_legs.h),
// each move the world's transition from the entry's cell with the next entry the leg's
// and the reward the world's plus the leg's handovers and failures, summed as the world
// sums them (GridWorld::complete), so the planner's returns are the world's bits.
#pragma once

#include <vector>

#include "sim_world/grid_world.h"

namespace skyroute {

class LegMdp {
 public:
  explicit LegMdp(const GridWorld& world);

  int stateCount() const { return static_cast<int>(state_.size()); }
  int actionCount() const { return actions_; }
  bool isGoal(int entry) const { return goal_[static_cast<std::size_t>(entry)] != 0; }
  bool isNoFly(int /*entry*/) const { return false; }  // no entry is over a no-fly cell
  int startCell() const { return 0; }                  // the take-off's entry
  int maxSteps() const { return max_steps_; }
  const Transition& transition(int entry, int action) const {
    return table_[static_cast<std::size_t>(entry) * static_cast<std::size_t>(actions_) +
                  static_cast<std::size_t>(action)];
  }
  // The world state (layer * cells + cell) of an entry.
  int worldState(int entry) const { return state_[static_cast<std::size_t>(entry)]; }

 private:
  int actions_;
  int max_steps_;
  std::vector<int> state_;
  std::vector<char> goal_;
  std::vector<Transition> table_;
};

}  // namespace skyroute
