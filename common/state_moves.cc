#include "common/state_moves.h"

#include <deque>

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

bool reachableOnTheMap(const Scenario& s, Cell from, Cell to) {
  const Grid& grid = s.grid;
  std::vector<char> blocked(static_cast<std::size_t>(grid.cellCount()), 0);
  for (Cell c : s.no_fly) blocked[static_cast<std::size_t>(grid.index(c))] = 1;
  std::vector<char> seen(blocked.size(), 0);
  std::deque<Cell> frontier = {from};
  seen[static_cast<std::size_t>(grid.index(from))] = 1;
  const int moves = planarMoveCount(s.actions);  // layers share the no-fly cells
  while (!frontier.empty()) {
    const Cell c = frontier.front();
    frontier.pop_front();
    if (c.x == to.x && c.y == to.y) return true;
    for (int a = 0; a < moves; ++a) {
      const Cell n{c.x + kMoves[static_cast<std::size_t>(a)].dx,
                   c.y + kMoves[static_cast<std::size_t>(a)].dy};
      if (!grid.contains(n)) continue;
      const auto i = static_cast<std::size_t>(grid.index(n));
      if (blocked[i] || seen[i]) continue;
      seen[i] = 1;
      frontier.push_back(n);
    }
  }
  return false;
}

}  // namespace skyroute
