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

MapRegions::MapRegions(const Scenario& s)
    : grid_(s.grid), region_(static_cast<std::size_t>(s.grid.cellCount()), 0) {
  for (Cell c : s.no_fly) region_[static_cast<std::size_t>(grid_.index(c))] = -1;
  const int moves = planarMoveCount(s.actions);
  std::vector<int> frontier;
  int regions = 0;
  for (int start = 0; start < grid_.cellCount(); ++start) {
    if (region_[static_cast<std::size_t>(start)] != 0) continue;  // no-fly, or labelled
    region_[static_cast<std::size_t>(start)] = ++regions;
    frontier.assign(1, start);
    while (!frontier.empty()) {
      const Cell c = grid_.cellAt(frontier.back());
      frontier.pop_back();
      for (int a = 0; a < moves; ++a) {
        const Cell n{c.x + kMoves[static_cast<std::size_t>(a)].dx,
                     c.y + kMoves[static_cast<std::size_t>(a)].dy};
        if (!grid_.contains(n)) continue;
        int& r = region_[static_cast<std::size_t>(grid_.index(n))];
        if (r != 0) continue;
        r = regions;
        frontier.push_back(grid_.index(n));
      }
    }
  }
}

bool MapRegions::connected(Cell from, Cell to) const {
  const int a = region_[static_cast<std::size_t>(grid_.index(from))];
  return a > 0 && a == region_[static_cast<std::size_t>(grid_.index(to))];
}

bool reachableOnTheMap(const Scenario& s, Cell from, Cell to) {
  return MapRegions(s).connected(from, to);
}

}  // namespace skyroute
