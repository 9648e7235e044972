// Where a move of the scenario's action set leads from a world state (layer * the grid's
// cells + cell): the one geometry the world's transition table (sim_world/grid_world.h)
// and the mobility legs (common/mobility_legs.h) share.
#pragma once

#include <vector>

#include "common/scenario.h"

namespace skyroute {

// A world state of a cell (its z the layer), and the cell of a state.
inline int worldState(const Grid& grid, Cell c) {
  return c.z * grid.cellCount() + grid.index(c);
}
inline Cell cellOfState(const Grid& grid, int state) {
  Cell c = grid.cellAt(state % grid.cellCount());
  c.z = state / grid.cellCount();
  return c;
}

// Per state: 1 where it is no-fly (a no-fly cell is no-fly in every layer).
std::vector<char> noFlyStates(const Scenario& scenario);

// The state `action` leads to from `state`, or -1 for a refused move: off the grid, into
// a no-fly state, a climb from the top layer or a descent from the lowest.
int moveTarget(const Scenario& scenario, const std::vector<char>& no_fly, int state, int action);

// The map's regions: the cells that are not no-fly, grouped into those the scenario's
// planar moves connect (breadth-first once; the move sets are symmetric, so a cell reaches
// another exactly when they share a region; layers share the no-fly cells). For many
// missions over one map: one pass, then each question is a lookup.
class MapRegions {
 public:
  explicit MapRegions(const Scenario& scenario);
  bool connected(Cell from, Cell to) const;

 private:
  const Grid& grid_;
  std::vector<int> region_;  // per planar cell, -1 for a no-fly cell
};

// Whether `to` can be reached from `from` over cells that are not no-fly, with the
// scenario's planar moves (MapRegions, for one question).
bool reachableOnTheMap(const Scenario& scenario, Cell from, Cell to);

}  // namespace skyroute
