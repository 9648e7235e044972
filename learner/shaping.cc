#include "learner/shaping.h"

#include <algorithm>
#include <cstdlib>

#include "common/actions.h"

namespace skyroute {

ShapingPotential::ShapingPotential(const Scenario& scenario)
    : enabled_(scenario.learning.shaping == Shaping::kDistance),
      diagonal_(planarMoveCount(scenario.actions) == 8),
      cost_per_cell_(
          std::max(0.0, -std::max(scenario.rewards.move, scenario.rewards.reliable_move))),
      last_move_cells_(diagonal_ ? kSqrt2 : 1.0),
      goal_reward_(scenario.rewards.goal),
      goal_(scenario.goal),
      grid_(scenario.grid) {}

double ShapingPotential::atState(int state) const {
  return enabled_ ? atCell(grid_.cellAt(state % grid_.cellCount()), goal_) : 0.0;
}

double ShapingPotential::atCell(Cell c, Cell goal) const {
  if (!enabled_) return 0.0;
  const int dx = std::abs(c.x - goal.x);
  const int dy = std::abs(c.y - goal.y);
  const double cells = diagonal_ ? std::max(dx, dy) + (kSqrt2 - 1.0) * std::min(dx, dy) : dx + dy;
  if (dx == 0 && dy == 0) return 0.0;
  return goal_reward_ - cost_per_cell_ * (cells - last_move_cells_);
}

}  // namespace skyroute
