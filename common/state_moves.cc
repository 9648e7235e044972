#include "common/state_moves.h"

#include "common/actions.h"

namespace skyroute {

std::vector<char> noFlyStates(const Scenario& scenario) {
  const int cells = scenario.grid.cellCount();
  const int layers = static_cast<int>(scenario.altitudes_m.size());
  std::vector<char> no_fly(static_cast<std::size_t>(cells) * static_cast<std::size_t>(layers), 0);
  for (int layer = 0; layer < layers; ++layer) {
    for (Cell c : scenario.no_fly)
      no_fly[static_cast<std::size_t>(layer * cells + scenario.grid.index(c))] = 1;
  }
  return no_fly;
}

int moveTarget(const Scenario& scenario, const std::vector<char>& no_fly, int state, int action) {
  const Grid& grid = scenario.grid;
  const int cells = grid.cellCount(), layer = state / cells;
  int next = -1;
  switch (verticalMove(scenario.actions, action)) {
    case Vertical::kClimb:
      if (layer + 1 < static_cast<int>(scenario.altitudes_m.size())) next = state + cells;
      break;
    case Vertical::kDescend:
      if (layer > 0) next = state - cells;
      break;
    case Vertical::kNone: {
      const Move& move = kMoves[static_cast<std::size_t>(action)];
      const Cell from = grid.cellAt(state % cells);
      const Cell to{from.x + move.dx, from.y + move.dy};
      if (grid.contains(to)) next = layer * cells + grid.index(to);
      break;
    }
  }
  return next >= 0 && !no_fly[static_cast<std::size_t>(next)] ? next : -1;
}

}  // namespace skyroute
